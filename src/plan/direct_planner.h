// "direct": pivot toward the target's centre the shorter way, drive straight there, stop. No
// return to North; the robot ends facing along its path (possibly between compass points).
#pragma once

#include "plan/planner.h"

namespace garcia::plan {

class DirectPlanner : public Planner {
 public:
  std::string name() const override { return "direct"; }  // registry name
  Plan plan(const PlanRequest& request) const override;   // see the file comment
};

}  // namespace garcia::plan
