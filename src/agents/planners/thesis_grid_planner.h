// "thesis-grid": the path of Appendix C's MoveRobotToTarget (Figure 27). The robot is taken to
// face North; it pivots in multiples of 45 degrees, moves diagonally one square at a time
// (0.5*sqrt(2) m each) until it shares the target's row or column, pivots, moves straight, and
// pivots back to North. Every cell passed lies between start and target, so it never leaves the
// map. Where the listing is wrong we do what its text and Figure 27 describe, and say so:
//  - its diagonal loop never updates the row (so it can overshoot the target's row): ours does;
//  - its turn onto the straight leg assumes the robot still faces North (it faces a diagonal):
//    ours turns from the diagonal it actually faces (45 degrees);
//  - it pivots -90, moves 0 m and pivots back when already on the target: ours does nothing;
//  - it ignores the facing the host gave: if that is known and not North, ours first pivots to
//    North (the shortest way), so that the listing's assumption holds.
#pragma once

#include "agents/planners/planner.h"

namespace garcia::agents {

class ThesisGridPlanner : public Planner {
 public:
  std::string name() const override { return "thesis-grid"; }  // registry name
  Plan plan(const PlanRequest& request) const override;        // see the file comment
};

}  // namespace garcia::agents
