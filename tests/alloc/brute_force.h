// Exhaustive optimal assignment for small problems (the tests' reference for hungarian).
#pragma once

#include <algorithm>
#include <limits>
#include <vector>

#include "alloc/cost_matrix.h"

namespace garcia::alloc::testing {

// Minimum total cost over all assignments with min(n, m) pairs. Exponential: n, m <= 8.
inline double brute_force_min_cost(const CostMatrix& c) {
  const bool flip = c.rows() > c.cols();
  const CostMatrix k = flip ? c.transposed() : c;  // rows <= cols
  const int n = k.rows(), m = k.cols();
  std::vector<char> used(static_cast<std::size_t>(m), 0);
  double best = std::numeric_limits<double>::infinity();
  auto rec = [&](auto&& self, int i, double sum) -> void {
    if (sum >= best) return;
    if (i == n) {
      best = sum;
      return;
    }
    for (int j = 0; j < m; ++j) {
      if (used[static_cast<std::size_t>(j)]) continue;
      used[static_cast<std::size_t>(j)] = 1;
      self(self, i + 1, sum + k.at(i, j));
      used[static_cast<std::size_t>(j)] = 0;
    }
  };
  rec(rec, 0, 0.0);
  return n == 0 ? 0.0 : best;
}

}  // namespace garcia::alloc::testing
