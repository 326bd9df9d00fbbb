#include "alloc/greedy.h"

#include <algorithm>
#include <tuple>

namespace garcia::alloc {

Assignment greedy_assignment(const CostMatrix& costs) {
  costs.check_finite();
  const int n = costs.rows(), m = costs.cols();
  Assignment a(static_cast<std::size_t>(n), -1);
  struct Pair {
    double cost;
    int i, j;
  };
  std::vector<Pair> pairs;
  pairs.reserve(static_cast<std::size_t>(n) * static_cast<std::size_t>(m));
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < m; ++j) pairs.push_back({costs.at(i, j), i, j});
  std::sort(pairs.begin(), pairs.end(), [](const Pair& x, const Pair& y) {
    return std::tie(x.cost, x.i, x.j) < std::tie(y.cost, y.i, y.j);
  });
  std::vector<char> col_taken(static_cast<std::size_t>(m), 0);
  int left = std::min(n, m);
  for (const Pair& p : pairs) {
    if (left == 0) break;
    if (a[static_cast<std::size_t>(p.i)] != -1 || col_taken[static_cast<std::size_t>(p.j)])
      continue;
    a[static_cast<std::size_t>(p.i)] = p.j;
    col_taken[static_cast<std::size_t>(p.j)] = 1;
    --left;
  }
  return a;
}

Solution GreedyAllocator::solve(const CostMatrix& costs) {
  Solution s;
  s.assignment = greedy_assignment(costs);
  return s;
}

}  // namespace garcia::alloc
