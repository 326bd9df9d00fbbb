// ssi-auction: the sequential single-item auction for routes (minisum). Every round each robot
// bids, for every unsold task, the marginal cost of inserting it at the best place in its own
// route; the lowest bid over all robots and tasks wins (ties: lower robot row, then lower task,
// then the earlier place) and the task joins that robot's route there. One task is sold per
// round, until every task is sold.
#pragma once

#include "alloc/routes.h"

namespace garcia::alloc {

// Where a task would go in a route, and what it would add to the route's length.
struct Insertion {
  double added = 0;  // marginal route length
  int position = 0;  // index in the route the task would take (0 = driven first)
};

// The cheapest place for `task` in robot `robot`'s `route` (earliest place on ties).
Insertion best_insertion(const RouteProblem& problem, int robot, const std::vector<int>& route,
                         int task);

class SsiAuctionAllocator : public RouteAllocator {
 public:
  // rounds = tasks sold; messages = n*(n-1) per round (every robot sends its best bid to every
  // other robot). Throws std::invalid_argument on a bad problem (check_route_problem).
  RouteSolution solve(const RouteProblem& problem) override;
};

}  // namespace garcia::alloc
