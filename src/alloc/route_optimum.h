// The exact optimum of a small static route problem, by exhaustive search over every way to
// put the tasks in order and cut that order into one route per robot, and the gap of a chosen
// plan to it (as the one-shot result compares an assignment with the optimal one).
#pragma once

#include "alloc/routes.h"

namespace garcia::alloc {

inline constexpr int kOptimumMaxRobots = 3;  // limits of the search (m! * C(m+n-1, n-1) plans)
inline constexpr int kOptimumMaxTasks = 8;

// The best routes under `objective` and their cost. Throws std::invalid_argument on a bad
// problem or beyond the limits (more than 3 robots or 8 tasks), saying so.
struct RouteOptimum {
  Routes routes;  // one optimal plan (the first found in task-order enumeration)
  double cost = 0;
};
RouteOptimum optimal_routes(const RouteProblem& problem, RouteObjective objective);

// A plan against the optimum of the same objective.
struct RouteGap {
  double cost = 0;       // routes_cost of the plan
  double optimum = 0;    // optimal_routes(...).cost
  double gap = 0;        // cost - optimum (>= 0 up to rounding)
  double gap_ratio = 0;  // gap / optimum (0 when the optimum is 0), as the one-shot cost
};
// Throws std::invalid_argument when `routes` is no partition of the tasks (route_problem_of)
// or as optimal_routes does.
RouteGap route_gap(const RouteProblem& problem, const Routes& routes, RouteObjective objective);

}  // namespace garcia::alloc
