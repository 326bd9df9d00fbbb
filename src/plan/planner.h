// Motion planners: from the robot's cell and facing to a list of Garcia behaviours (move in
// metres, pivot in radians, positive = counter-clockwise, wait in seconds) that bring it to a
// target cell. Pure functions of their input; no physics, no clock. Built-ins: "thesis-grid"
// (Appendix C's MoveRobotToTarget, Figure 27) and "direct" (turn toward the target, drive
// straight) ignore the occupancy map; map-aware planners use it and the cells to avoid.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "maps/occupancy.h"
#include "core/cell.h"
#include "maps/compass.h"
#include "maps/grid.h"
#include "physics/robot_hardware.h"

namespace garcia::plan {

// One behaviour to queue: kMove (metres), kPivot (radians, positive = counter-clockwise) or
// kWheels (wait in place: both wheels at 0 for `value` seconds).
struct MotionStep {
  BehaviorKind kind = BehaviorKind::kMove;  // kMove, kPivot or kWheels (a wait)
  double value = 0;                         // metres (move), radians (pivot), seconds (wait)
  bool operator==(const MotionStep&) const = default;
};

// What to plan: from `start` facing `facing` to `target`, on `grid`.
struct PlanRequest {
  maps::GridSpec grid;                    // the map: rows, cols and square (metres) are used
  Cell start;                  // the robot's cell
  maps::Dir facing = maps::Dir::kN;   // its facing (kUnknown = assume North)
  Cell target;                 // where to go
  std::optional<double> start_yaw;  // the real heading (world yaw, odometry); overrides facing
  const maps::OccupancyMap* occupancy = nullptr;  // static map (null or empty: all free); not owned
  std::vector<Cell> avoid;             // cells to treat as blocked too (seen occupied)
};

// Wheel travel of a pivot, metres per radian: half the Garcia's track (0.1778 m). A pivot of
// angle a moves each wheel |a| * this, which at the cruise speed takes as long as driving that
// far, so path costs (metres) = metres driven + this * |radians turned| (docs/motion.md).
inline constexpr double kPivotMetresPerRadian = 0.1778 / 2;

// The planned behaviours and where they should leave the robot.
struct Plan {
  std::vector<MotionStep> steps;  // in execution order
  std::vector<Cell> cells;   // the cells passed through, start and end included
  double end_yaw = 0;             // predicted facing at the end (world yaw, radians)
  bool reachable = true;          // false: no path (steps empty; `why` says what blocks it)
  std::string why;                // when unreachable: a reason naming the cell / blocker
};

// Path cost of a plan in metres: metres moved + kPivotMetresPerRadian * |radians pivoted|
// (waits cost nothing). What allocator.costs "path" puts in the cost matrix.
double path_cost_m(const Plan& plan);

// A team plan request (planners that coordinate robots, e.g. "prioritized"): every robot of the
// decision with its start and target, in the order the planner gives priority to.
struct TeamMember {
  std::string address;              // the robot's address (priority order: ascending)
  Cell start;                  // its cell when the decision was made
  maps::Dir facing = maps::Dir::kN;   // its facing then
  std::optional<double> start_yaw;  // its real heading, if known (self: odometry)
  int target = -1;                  // index into TeamPlanRequest::targets, -1: none (stays put)
};
struct TeamPlanRequest {
  maps::GridSpec grid;                            // the map (rows, cols, square)
  const maps::OccupancyMap* occupancy = nullptr;  // static map; not owned
  std::vector<Cell> targets;           // the decision's targets
  std::vector<TeamMember> members;          // every robot, any order (sorted by the planner)
  double speed_mps = 0.20;                  // cruise speed the robots drive at
  double accel_mps2 = 0.5;                  // their acceleration limit
  double margin_s = 1.0;  // "prioritized": time kept between two robots' use of one cell
};

class Planner {
 public:
  virtual ~Planner() = default;
  virtual std::string name() const = 0;  // registry name, e.g. "thesis-grid"
  // Throws std::invalid_argument if start or target is outside the grid.
  virtual Plan plan(const PlanRequest& request) const = 0;
  // True for planners that plan the whole team at once (plan_team); the agent then asks for
  // every robot's plan and follows its own.
  virtual bool plans_team() const { return false; }
  // One plan per member, in the order of request.members. Default: plan() for each alone.
  virtual std::vector<Plan> plan_team(const TeamPlanRequest& request) const;
  // True if the planner reads PlanRequest::occupancy / avoid (the robot may replan around
  // what its rangers saw); thesis-grid and direct do not.
  virtual bool uses_map() const { return false; }
};

// A built-in planner: its registry name and a one-line description (`arena list planners`).
struct PlannerInfo {
  std::string name;         // what a scenario's "planner" names
  std::string description;  // what it does, one line
};
std::vector<PlannerInfo> planner_list();   // the built-ins, in registration order
std::vector<std::string> planner_names();  // their names, in the same order
// The built-in planner of that name; throws std::invalid_argument naming the choices.
std::unique_ptr<Planner> make_planner(std::string_view name);

// Throws std::invalid_argument unless the grid is 1..100 x 1..100 with a positive square and
// both cells of the request lie on it. Shared by the planners.
void validate_request(const PlanRequest& request);

}  // namespace garcia::plan
