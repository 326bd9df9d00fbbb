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
// "thesis-grid-no-final-pivot" is the same path without the thesis's North convention: it
// starts from the robot's facing (no pivot to North first), turns straight onto each leg's
// heading, and ends facing its last leg's heading (no pivot back to North).
#pragma once

#include "plan/planner.h"

namespace garcia::plan {

inline constexpr const char* kThesisGridName = "thesis-grid";                        // thesis's
inline constexpr const char* kThesisGridNoPivotName = "thesis-grid-no-final-pivot";  // option

class ThesisGridPlanner : public Planner {
 public:
  // final_pivot: the thesis's behaviour (face North before and after); false: the variant.
  explicit ThesisGridPlanner(bool final_pivot = true) : final_pivot_(final_pivot) {}
  std::string name() const override {  // registry name
    return final_pivot_ ? kThesisGridName : kThesisGridNoPivotName;
  }
  Plan plan(const PlanRequest& request) const override;  // see the file comment

 private:
  bool final_pivot_;  // face North before the path and pivot back to North after it
};

}  // namespace garcia::plan
