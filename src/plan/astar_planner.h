// "astar": the shortest route on the occupancy map in the thesis's motion vocabulary (moves
// between cell centres, pivots in multiples of 45 degrees), by A* over (cell, heading). Cost =
// wheel travel in metres (path_cost_m): metres driven + kPivotMetresPerRadian * |radians|.
// The first pivot turns from the robot's real heading (start_yaw, else its facing) to the
// chosen compass point; there is no pivot back to North at the end. A diagonal never cuts an
// obstacle's corner. Straight runs are merged into one move and turns into one pivot. No route:
// Plan::reachable = false with a reason (never an exception). Ties are broken by fixed rules,
// so every robot computes the same plan from the same input. docs/motion.md.
#pragma once

#include "plan/grid_search.h"
#include "plan/planner.h"

namespace garcia::plan {

class AStarPlanner : public Planner {
 public:
  std::string name() const override { return "astar"; }  // registry name
  Plan plan(const PlanRequest& request) const override;  // see the file comment
  bool uses_map() const override { return true; }        // reads occupancy and avoid
};

// The same search on rules the caller built (the prioritized planner adds robots' cells);
// the request must already be valid (validate_request).
Plan astar_plan(const PlanRequest& request, const MoveRules& rules);

}  // namespace garcia::plan
