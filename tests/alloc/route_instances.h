// Route problems for the route allocator tests: robots and tasks on a line (hand-worked
// cases) or on a grid (seeded random ones), travel the distance between them.
#pragma once

#include <cmath>
#include <vector>

#include "alloc/costs.h"
#include "alloc/routes.h"
#include "core/rng.h"

namespace garcia::alloc::testing {

// Robots and tasks at points of a line; every cost is the distance |a - b|.
inline RouteProblem line_problem(const std::vector<double>& robots,
                                 const std::vector<double>& tasks) {
  const int n = static_cast<int>(robots.size()), m = static_cast<int>(tasks.size());
  RouteProblem p{CostMatrix(n, m), CostMatrix(m, m)};
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < m; ++j)
      p.robot_task.at(i, j) =
          std::fabs(robots[static_cast<std::size_t>(i)] - tasks[static_cast<std::size_t>(j)]);
  for (int a = 0; a < m; ++a)
    for (int b = 0; b < m; ++b)
      p.task_task.at(a, b) =
          std::fabs(tasks[static_cast<std::size_t>(a)] - tasks[static_cast<std::size_t>(b)]);
  return p;
}

// n robots and m tasks at random cells of a grid x grid map, cell distances; robot-to-task
// costs also get the thesis's tie-break (below 0.01) when `tiebreak`.
inline RouteProblem random_route_problem(Rng& rng, int n, int m, int grid = 10,
                                         bool tiebreak = true) {
  auto cell = [&] {
    return Cell{static_cast<int>(rng.uniform_int(0, grid - 1)),
                static_cast<int>(rng.uniform_int(0, grid - 1))};
  };
  std::vector<Cell> robots, tasks;
  for (int i = 0; i < n; ++i) robots.push_back(cell());
  for (int j = 0; j < m; ++j) tasks.push_back(cell());
  RouteProblem p{distance_costs(robots, tasks), distance_costs(tasks, tasks)};
  if (tiebreak) add_tiebreak(p.robot_task, rng);
  return p;
}

}  // namespace garcia::alloc::testing
