#include "alloc/greedy_online.h"

#include <algorithm>
#include <limits>

namespace garcia::alloc {

RouteSolution GreedyOnlineAllocator::solve(const RouteProblem& problem) {
  check_route_problem(problem);
  const int n = problem.robot_task.rows(), m = problem.robot_task.cols();
  RouteSolution s;
  s.routes.assign(static_cast<std::size_t>(n), {});
  std::vector<double> idle_at(static_cast<std::size_t>(n), 0.0);  // route length so far
  std::vector<char> taken(static_cast<std::size_t>(m), 0);
  auto travel = [&](int i, int t) {  // from where robot i is once it has driven its route
    const std::vector<int>& r = s.routes[static_cast<std::size_t>(i)];
    return r.empty() ? problem.robot_task.at(i, t) : problem.task_task.at(r.back(), t);
  };
  for (int step = 0; step < m; ++step) {
    const double first = *std::min_element(idle_at.begin(), idle_at.end());
    int wi = -1, wt = -1;
    double low = std::numeric_limits<double>::infinity();
    for (int i = 0; i < n; ++i) {
      if (idle_at[static_cast<std::size_t>(i)] != first) continue;  // still driving
      for (int t = 0; t < m; ++t) {
        if (taken[static_cast<std::size_t>(t)]) continue;
        const double c = travel(i, t);
        if (wi < 0 || c < low) {  // strict: the lower robot, then the lower task keeps a tie
          low = c;
          wi = i;
          wt = t;
        }
      }
    }
    s.routes[static_cast<std::size_t>(wi)].push_back(wt);
    taken[static_cast<std::size_t>(wt)] = 1;
    idle_at[static_cast<std::size_t>(wi)] += low;
  }
  return s;
}

}  // namespace garcia::alloc
