// The motion of one robot toward its round's target: the plan, the behaviours queued on the
// body, and what the robot does while it drives. Planners that ignore the map (thesis-grid,
// direct) run open loop, as the thesis's robots did: every behaviour queued at once, rangers
// off. Map-aware planners (Planner::uses_map()) and team planners run step by step so that each
// step sets the front rangers, and a stop by a ranger, a stall or an edge detector leads to a
// backoff, a replan around the cell seen blocked, or the end of the attempt with a reason
// (docs/motion.md, "Reactions"); a robot whose target is another's only way through first
// parks off the passage (plan/parking.h). The robot core (agents/agent_core.h) concludes the
// round when update() says the motion is over.
#pragma once

#include <cstdint>
#include <deque>
#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "agents/round_state.h"
#include "core/rng.h"
#include "physics/robot_hardware.h"
#include "plan/planner.h"

namespace garcia::agents {

// One behaviour still to run in step-by-step motion (map-aware planners).
struct QueuedStep {
  plan::MotionStep step;           // what to queue on the body
  bool plan = false;         // part of the plan to the target (false: a reaction, e.g. a backoff)
  bool rangers_off = false;  // a move resumed past a known obstacle: front rangers stay off
};

// A cell the rangers or the edge detectors found blocked (PlanRequest::avoid).
struct AvoidedCell {
  net::Cell cell;      // the cell
  SimNanos until = 0;  // avoided until then (sim time)
  bool ledge = false;  // beyond a table edge: avoided for the rest of the round
};

// Step-by-step motion with sensor reactions (docs/motion.md, "Reactions").
struct MotionState {
  bool stepwise = false;                    // one behaviour at a time (planner uses the map)
  std::deque<QueuedStep> queue;             // steps still to run, in order
  std::optional<QueuedStep> running;        // the step on the body now
  Pose2 step_start;                         // odometry when the running step was queued
  bool replan_after = false;                // when the queue runs dry: plan again to the target
  std::vector<AvoidedCell> avoided;         // cells to plan around, oldest first
  int replans = 0;                          // plans made again for this target
  net::Cell last_blocked = kUnsetLocation;  // the cell of the last stop
  BehaviorStatus last_status = BehaviorStatus::kNormal;  // and the status that ended it
  net::Cell passed_once = kUnsetLocation;  // head-on: the cell ahead of an unmarked first stop
  std::optional<net::Cell> ledge;          // the cell beyond the table edge, if one was met
  std::string outcome, detail;             // set when a reaction ends the attempt
  int centrings = 0;                       // drives back onto the target's centre (see
                                           // kRecentreM in motion_controller.cc)
  // Parking (plan/parking.h): the target is another robot's only way through, so the robot
  // first drives to `waypoint` and waits there until those robots have reported where they
  // ended (their LOC differs from `hold_for`'s start cell) or until `hold_until`.
  std::optional<net::Cell> waypoint;                        // the waiting cell, while held
  std::vector<std::pair<std::string, net::Cell>> hold_for;  // (address, start cell) per robot
  SimNanos hold_until = 0;                                  // waits no longer than this
  std::optional<double> start_yaw;  // the first plan's heading after driving onto its cell
};

class MotionController {
 public:
  // `config`, `body`, `planner` and `reaction_rng` (backoff waits) must outlive it.
  MotionController(const AgentConfig& config, RobotHardware& body, const plan::Planner& planner,
                   Rng& reaction_rng);
  // Plans from the round's start to `target` (r.target is set to it) and queues the plan: all
  // of it (open loop) or its first step (step by step). An unreachable plan ends the motion
  // at the next update() with outcome "unreachable".
  void start(Round& r, const std::map<std::string, Peer>& peers, int target, SimNanos now);
  // Takes the body's results into the round's record and, step by step while `moving` (not
  // stopping), runs the next step or reacts. True: the motion is over (the body is idle and
  // nothing is queued or left to react to).
  bool update(Round& r, const std::map<std::string, Peer>& peers, bool moving, SimNanos now);
  void finish();  // the motion is over: step by step, front rangers off (a STOP may cut a move)
  void reset();   // nothing queued, nothing known (a route's next task starts afresh)
  bool stepwise() const { return m_.stepwise; }  // one behaviour at a time
  // Open loop with behaviours still running: nothing to do until the body reports.
  bool waiting_on_body() const { return !m_.stepwise && !ids_.empty(); }
  const std::string& outcome() const { return m_.outcome; }  // set when a reaction ended it
  const std::string& detail() const { return m_.detail; }    // what it says of that

 private:
  plan::Plan plan_own(int target);  // this robot's plan from the round's start
  // Before the first plan: steps onto the centre of its cell (and, for a plan that assumes
  // the LOC's compass facing, onto that facing) when odometry puts it off (a STOP, a push).
  std::vector<plan::MotionStep> onto_own_cell();
  bool step_on(SimNanos now);   // stepwise: next step / reaction; true = motion over
  void run_step(SimNanos now);  // queue the next step of the motion queue
  void arm_rangers();           // front thresholds for the running step, this tick
  void react(const BehaviorResult& b, SimNanos now);  // a plan step ended other than NORMAL
  struct StopSite {            // where a plan step that ended other than NORMAL left the robot
    double reverse = 0;        // metres back to the last cell centre it passed
    net::Cell here;            // that cell
    net::Cell seen;            // the cell of what stopped it, by the rangers or the bumper
  };
  StopSite stop_site(const BehaviorResult& b, const maps::GridSpec& grid) const;
  // The front ranger that ended a move (`status`) sees a cell the map already blocks, or off it.
  bool saw_known_obstacle(BehaviorStatus status, const Pose2& o,
                          const maps::GridSpec& grid) const;
  void replan(SimNanos now);  // plan again from odometry around avoided cells
  // Parking off a passage (motion_parking.cc): sets the waiting cell before the first plan.
  void choose_parking(int target, SimNanos now);
  bool hold_step(SimNanos now);     // at the waiting cell: wait more (true) or drive on (false)
  bool count_replan(SimNanos now);  // false: the limit is reached (outcome set)

  const AgentConfig& config_;                            // the robot's configuration
  RobotHardware& body_;                                  // what it drives
  const plan::Planner* planner_;                         // how it plans
  Rng& reaction_rng_;                                    // backoff waits after a sensor stop
  Round* round_ = nullptr;                               // the round of the current call
  const std::map<std::string, Peer>* peers_ = nullptr;   // and what the robot knows of peers
  MotionState m_;                                        // the steps and reactions
  std::vector<std::uint64_t> ids_;                       // queued behaviours not yet reported
};

}  // namespace garcia::agents
