// "prioritized": cooperative A* (Silver 2005) for a team. Robots are planned one after another
// in address order (ascending as IPv4 numbers) on a space-time reservation table, so that no two
// robots cover one cell within TeamPlanRequest::margin_s of each other; a robot that must let
// another pass waits in place (a MotionStep kWheels). Time runs in 0.25 s slots; drives and
// pivots last as the trapezoidal profile says at the team's speed and acceleration. A robot
// not yet planned stands on its start cell and will stay on its target, so the ones before it
// go around both when they can (and through them when they cannot).
// A robot with no such plan is moved to the front and everyone is planned again; if it still
// has none it falls back to its plain astar path (Plan::why says so). Every robot computes
// the same plans from the same decision, whatever the order of the members. One robot alone:
// the astar plan. docs/motion.md.
#pragma once

#include "plan/planner.h"

namespace garcia::plan {

class PrioritizedPlanner : public Planner {
 public:
  std::string name() const override { return "prioritized"; }  // registry name
  Plan plan(const PlanRequest& request) const override;        // = astar
  bool uses_map() const override { return true; }              // reads occupancy and avoid
  bool plans_team() const override { return true; }            // plan_team coordinates
  // One plan per member, in the order of request.members. Throws std::invalid_argument for a
  // map or cell that validate_request rejects, or a speed / acceleration <= 0 or margin < 0.
  std::vector<Plan> plan_team(const TeamPlanRequest& request) const override;
};

inline constexpr double kTeamSlotSeconds = 0.25;  // time step of the reservation table

}  // namespace garcia::plan
