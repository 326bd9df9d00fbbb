#include "plan/direct_planner.h"

#include <cmath>

#include "maps/compass.h"

namespace garcia::plan {

Plan DirectPlanner::plan(const PlanRequest& r) const {
  validate_request(r);
  Plan out;
  out.cells.push_back(r.start);
  const double start_yaw = maps::dir_to_yaw(r.facing);
  out.end_yaw = start_yaw;
  const int drow = r.target.row - r.start.row;
  const int dcol = r.target.col - r.start.col;
  if (drow == 0 && dcol == 0) return out;
  // World frame: x East = +col, y North = -row.
  const double bearing = std::atan2(-static_cast<double>(drow), static_cast<double>(dcol));
  const double turn = maps::wrap_angle(bearing - start_yaw);
  if (std::abs(turn) > 1e-12) out.steps.push_back({BehaviorKind::kPivot, turn});
  out.steps.push_back({BehaviorKind::kMove, std::hypot(drow, dcol) * r.grid.square});
  out.cells.push_back(r.target);
  out.end_yaw = bearing;
  return out;
}

}  // namespace garcia::plan
