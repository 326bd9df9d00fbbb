// greedy-online: the baseline of time-extended allocation, "an idle robot takes the nearest
// unassigned task", played out over route length as if every robot drove at the same speed.
// Every robot starts idle at length 0. Repeatedly, among the robots that become idle first
// (smallest route length so far, exactly equal), the cheapest (robot, unassigned task) pair
// by travel from where that robot then is wins (ties: lower robot row, then lower task); the
// task is appended to the robot's route and the robot is idle again at its new length. So at
// the start it is the one-target greedy, and every task ends on a route.
#pragma once

#include "alloc/routes.h"

namespace garcia::alloc {

class GreedyOnlineAllocator : public RouteAllocator {
 public:
  // rounds = 0 and messages = 0: a one-pass solver on the shared matrices. Throws
  // std::invalid_argument on a bad problem (check_route_problem).
  RouteSolution solve(const RouteProblem& problem) override;
};

}  // namespace garcia::alloc
