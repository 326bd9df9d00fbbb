#include "alloc/ssi_auction.h"

#include <limits>

namespace garcia::alloc {

Insertion best_insertion(const RouteProblem& p, int robot, const std::vector<int>& route,
                         int task) {
  const CostMatrix& rt = p.robot_task;
  const CostMatrix& tt = p.task_task;
  if (route.empty()) return {rt.at(robot, task), 0};
  // Before the first task: the robot drives to `task`, then on to the old first one.
  Insertion best{rt.at(robot, task) + tt.at(task, route.front()) - rt.at(robot, route.front()), 0};
  for (std::size_t k = 1; k < route.size(); ++k) {  // between route[k-1] and route[k]
    const double added =
        tt.at(route[k - 1], task) + tt.at(task, route[k]) - tt.at(route[k - 1], route[k]);
    if (added < best.added) best = {added, static_cast<int>(k)};
  }
  const double at_end = tt.at(route.back(), task);
  if (at_end < best.added) best = {at_end, static_cast<int>(route.size())};
  return best;
}

RouteSolution SsiAuctionAllocator::solve(const RouteProblem& problem) {
  check_route_problem(problem);
  const int n = problem.robot_task.rows(), m = problem.robot_task.cols();
  RouteSolution s;
  s.routes.assign(static_cast<std::size_t>(n), {});
  // bids[i*m + t]: robot i's bid for task t. Only the winner's route changes in a round, so
  // only its bids are recomputed; everyone else's stay what they were.
  std::vector<Insertion> bids(static_cast<std::size_t>(n) * static_cast<std::size_t>(m));
  auto bid = [&](int i, int t) -> Insertion& {
    return bids[static_cast<std::size_t>(i) * static_cast<std::size_t>(m) +
                static_cast<std::size_t>(t)];
  };
  std::vector<char> sold(static_cast<std::size_t>(m), 0);
  for (int i = 0; i < n; ++i)
    for (int t = 0; t < m; ++t) bid(i, t) = best_insertion(problem, i, {}, t);
  for (int round = 0; round < m; ++round) {
    int wi = -1, wt = -1;
    double low = std::numeric_limits<double>::infinity();
    for (int i = 0; i < n; ++i)  // row order then task order: strict < keeps the lower ones
      for (int t = 0; t < m; ++t)
        if (!sold[static_cast<std::size_t>(t)] && (wi < 0 || bid(i, t).added < low)) {
          low = bid(i, t).added;
          wi = i;
          wt = t;
        }
    std::vector<int>& route = s.routes[static_cast<std::size_t>(wi)];
    route.insert(route.begin() + bid(wi, wt).position, wt);
    sold[static_cast<std::size_t>(wt)] = 1;
    for (int t = 0; t < m; ++t)
      if (!sold[static_cast<std::size_t>(t)]) bid(wi, t) = best_insertion(problem, wi, route, t);
    ++s.rounds;
    s.messages += static_cast<long long>(n) * static_cast<long long>(n - 1);
  }
  return s;
}

}  // namespace garcia::alloc
