// Private parts of AgentCore shared by its two source files (agent_core.cc: messages, timers,
// motion; agent_round.cc: the decision round). Not part of the public API.
#pragma once

#include <chrono>
#include <deque>
#include <map>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "agents/agent_core.h"

namespace garcia::agents {

struct AgentCore::Peer {
  SimNanos first_heard = 0;                          // sim time it was first heard of
  SimNanos last_heard = 0;                           // sim time of its last message
  int order = 0;                                     // 0 for the first robot learnt, 1, ...
  std::optional<net::ControlLoc> loc;                // from BEACON|..|LOC or Q|..|LOC
  std::map<int, std::vector<double>> round_vectors;  // distributed: round -> its vector
  bool idle = false;     // autonomous: said IDLE since our last round began, no round traffic since
  int idle_rounds = -1;  // autonomous: the round count of its last IDLE (older ones are dropped)
  SimNanos last_common = -1;  // autonomous: its last message sent to every robot (beacon, IDLE,
                              // DONE): every robot has heard it then, so they agree on silence
  // The last PREF, as parsed off the wire; set and cleared only through set_pref().
  const std::optional<std::vector<net::PrefEntry>>& pref() const { return pref_; }
  void set_pref(std::optional<std::vector<net::PrefEntry>> p) {
    pref_ = std::move(p);
    row_for_ = -1;
  }
  // AgentCore::peer_row's answer for m targets, kept until the PREF changes: the round asks
  // for every peer's row after every message, which would otherwise rebuild N rows of m
  // values N times a tick.
  mutable int row_for_ = -1;                        // m the row below is for (-1: none yet)
  mutable std::optional<std::vector<double>> row_;  // the row, or nullopt if it does not fit

 private:
  std::optional<std::vector<net::PrefEntry>> pref_;
};

// Margin added to a task's service time before the robot drives on (or, autonomous, says DONE):
// the mission's ground truth must see it still on the cell when the service time is up.
inline constexpr double kServeMarginS = 0.1;

// One behaviour still to run in step-by-step motion (map-aware planners, agent_motion.cc).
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
                                           // kRecentreM in agent_motion.cc)
  // Parking (plan/parking.h): the target is another robot's only way through, so the robot
  // first drives to `waypoint` and waits there until those robots have reported where they
  // ended (their LOC differs from `hold_for`'s start cell) or until `hold_until`.
  std::optional<net::Cell> waypoint;                        // the waiting cell, while held
  std::vector<std::pair<std::string, net::Cell>> hold_for;  // (address, start cell) per robot
  SimNanos hold_until = 0;                                  // waits no longer than this
  std::optional<double> start_yaw;  // the first plan's heading after driving onto its cell
};

struct AgentCore::Round {
  DecisionRecord rec;                                // what goes into the result
  SimNanos phase_started = 0;                        // entry into the current waiting phase
  SimNanos next_query = 0;                           // when to ask WHERE / WHAT / nudge again
  std::chrono::steady_clock::time_point wall_begin;  // for decide_wall_ms
  // The assignment is known: its wall time, from this round's BEGIN and on the steady clock.
  void stamp_decided() {
    const auto now = std::chrono::steady_clock::now();
    rec.decide_wall_ms = std::chrono::duration<double, std::milli>(now - wall_begin).count();
    rec.decided_wall_s = std::chrono::duration<double>(now.time_since_epoch()).count();
  }
  int map_rows = 0, map_cols = 0;  // snapshot at the start of the decision
  std::vector<net::Cell> targets;  // snapshot
  net::ControlLoc own;             // snapshot of own LOC
  std::vector<double> own_row;     // own PREF values as on the wire, by target (kThesisPref: the
                                   // current row as computed, unrounded, as Appendix C keeps it)
  std::set<std::string> excluded;  // left out of this decision
  std::set<std::string> asked_where, asked_what;  // asked at least once (repeats counted)
  std::vector<std::string> rows;                  // matrix row order (self included)
  // distributed allocators
  std::unique_ptr<alloc::DistributedAllocator> dist;
  int current = 0;                               // round being collected
  std::vector<std::vector<double>> own_history;  // own vector per round, as on the wire
  bool done = false;                             // the allocator gave its answer
  std::vector<double> final_outgoing;            // when done: answer to later-round queries
  // motion
  int target = -1;                           // target being driven to
  std::vector<int> route;                    // routes: own tasks in order (route[leg] = target)
  std::size_t leg = 0;                       // routes: the task being driven to or held
  SimNanos serve_until = 0;                  // kServing: when to drive on
  std::vector<std::uint64_t> behaviour_ids;  // queued behaviours not yet reported
  MotionState motion;                        // step-by-step motion and its reactions
};

// PREF / XPREF entries as a row by target index if they name each of 0..m-1 exactly once.
std::optional<std::vector<double>> row_by_target(const std::vector<net::PrefEntry>& e, int m);

}  // namespace garcia::agents
