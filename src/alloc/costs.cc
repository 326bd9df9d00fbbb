#include "alloc/costs.h"

#include <cmath>

namespace garcia::alloc {

double cell_distance(Cell a, Cell b) {
  const double dr = static_cast<double>(a.row) - static_cast<double>(b.row);
  const double dc = static_cast<double>(a.col) - static_cast<double>(b.col);
  return std::sqrt(dr * dr + dc * dc);
}

CostMatrix distance_costs(const std::vector<Cell>& robots,
                          const std::vector<Cell>& targets) {
  CostMatrix c(static_cast<int>(robots.size()), static_cast<int>(targets.size()));
  for (int i = 0; i < c.rows(); ++i)
    for (int j = 0; j < c.cols(); ++j)
      c.at(i, j) =
          cell_distance(robots[static_cast<std::size_t>(i)], targets[static_cast<std::size_t>(j)]);
  return c;
}

double tiebreak_amount(Rng& rng) {
  return rng.uniform() * kTieBreakRange;
}

void add_tiebreak(std::span<double> row, Rng& rng) {
  for (double& v : row) v += tiebreak_amount(rng);
}

void add_tiebreak(CostMatrix& costs, Rng& rng) {
  for (int i = 0; i < costs.rows(); ++i) add_tiebreak(costs.row(i), rng);
}

}  // namespace garcia::alloc
