#include "episode/assignment_cost.h"

#include <cmath>
#include <set>

#include "agents/allocators/cost_matrix.h"
#include "agents/allocators/hungarian.h"

namespace garcia::episode {

std::vector<std::vector<double>> distance_matrix_m(const Scenario& s, const GridSpec& grid) {
  std::vector<std::vector<double>> m;
  for (const RobotSpec& r : s.robots) {
    std::vector<double> row;
    for (const Cell& t : s.targets) {
      row.push_back(std::hypot(r.cell.row - t.row, r.cell.col - t.col) * grid.square);
    }
    m.push_back(std::move(row));
  }
  return m;
}

CostOut assignment_cost(const Scenario& s, const GridSpec& grid,
                        const std::vector<TargetChoice>& assignment) {
  const auto rows = distance_matrix_m(s, grid);
  CostOut c;
  for (std::size_t i = 0; i < assignment.size() && i < rows.size(); ++i) {
    const TargetChoice& t = assignment[i];
    if (t && *t >= 0 && static_cast<std::size_t>(*t) < s.targets.size()) {
      c.chosen_m += rows[i][static_cast<std::size_t>(*t)];
    }
  }
  const alloc::CostMatrix costs = alloc::CostMatrix::from_rows(rows);
  c.optimal_m = alloc::total_cost(costs, alloc::hungarian_assignment(costs));
  c.gap_m = c.chosen_m - c.optimal_m;
  c.gap_ratio = c.optimal_m > 0 ? c.gap_m / c.optimal_m : 0.0;
  return c;
}

bool no_target_twice(const std::vector<TargetChoice>& assignment) {
  std::set<int> held;
  for (const TargetChoice& t : assignment) {
    if (t && !held.insert(*t).second) return false;
  }
  return true;
}

}  // namespace garcia::episode
