// Motion planners: from the robot's cell and facing to a list of Garcia behaviours (move in
// metres, pivot in radians, positive = counter-clockwise) that bring it to a target cell.
// Pure functions of their input; no physics, no clock. Built-ins: "thesis-grid" (Appendix C's
// MoveRobotToTarget, Figure 27) and "direct" (turn toward the target, drive straight).
#pragma once

#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "net/message.h"
#include "physics/grid.h"
#include "physics/robot_hardware.h"

namespace garcia::agents {

// One behaviour to queue: kMove (metres) or kPivot (radians, positive = counter-clockwise).
struct MotionStep {
  BehaviorKind kind = BehaviorKind::kMove;  // kMove or kPivot (never kWheels)
  double value = 0;                         // metres (move) or radians (pivot)
  bool operator==(const MotionStep&) const = default;
};

// What to plan: from `start` facing `facing` to `target`, on `grid`.
struct PlanRequest {
  GridSpec grid;                   // the map: rows, cols and square (metres) are used
  net::Cell start;                 // the robot's cell
  net::Dir facing = net::Dir::kN;  // its facing (kUnknown = assume North)
  net::Cell target;                // where to go
};

// The planned behaviours and where they should leave the robot.
struct Plan {
  std::vector<MotionStep> steps;  // in execution order
  std::vector<net::Cell> cells;   // the cells passed through, start and end included
  double end_yaw = 0;             // predicted facing at the end (world yaw, radians)
};

class Planner {
 public:
  virtual ~Planner() = default;
  virtual std::string name() const = 0;  // registry name, e.g. "thesis-grid"
  // Throws std::invalid_argument if start or target is outside the grid.
  virtual Plan plan(const PlanRequest& request) const = 0;
};

std::vector<std::string> planner_names();  // the built-ins, in registration order
// The built-in planner of that name; throws std::invalid_argument naming the choices.
std::unique_ptr<Planner> make_planner(std::string_view name);

// Throws std::invalid_argument unless the grid is 1..100 x 1..100 with a positive square and
// both cells of the request lie on it. Shared by the planners.
void validate_request(const PlanRequest& request);

}  // namespace garcia::agents
