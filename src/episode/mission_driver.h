// A mission's run-time side in an episode (docs/missions.md): the tracker of served targets, the
// cancel events, and the built-in host's next round (replan on-idle and on-change), the STOP
// that interrupts the team when the mission changes (on-change) or the TAR update
// (autonomous). The World's tick callback (every agent parked in lockstep) feeds it; the host
// thread asks it for a round, a STOP or a TAR on its next tick (HostCore::set_round_feed,
// set_stop_feed, set_tar_feed), so what the host sends depends only on the ticks.
#pragma once

#include <mutex>
#include <optional>
#include <vector>

#include "agents/agent_core.h"
#include "episode/mission_tracker.h"
#include "episode/scenario.h"

namespace garcia::episode {

class MissionDriver {
 public:
  MissionDriver(const Scenario& s, const maps::GridSpec& grid);

  // World thread, tick callback: the events due (cancels applied here; the fail and recover
  // events returned, for the caller to power the robots off and on), the tracker, and whether
  // an on-idle round is due (every working robot idle since the last round began, no service
  // running, a target open).
  std::vector<EventSpec> on_tick(double now_s, const std::vector<RobotTick>& robots,
                                 const std::vector<agents::AgentPhase>& phases);
  // Host thread: the cells of the round due (taken once), else nullopt.
  std::optional<std::vector<Cell>> take_round();
  // Host thread, on-change: true once when the team is to be interrupted (STOP to every robot).
  bool take_stop();
  int interruptions() const;  // STOPs that flushed at least one robot mid-motion
  // Host thread, replan autonomous: the open targets to send as TAR (no BEGIN) since a target
  // appeared or was cancelled or a robot recovered (taken once), else nullopt.
  std::optional<std::vector<Cell>> take_tar();
  bool finished() const;                      // every target served or cancelled
  bool service_pending() const;               // a robot is holding a target for its service_s
  MissionTracker tracker() const;             // a copy of the tracker's state
  std::vector<Cell> initial_targets() const;  // the targets known at t = 0 (the first TAR)
  std::vector<std::optional<double>> failed_s() const;   // robot i's first failure (null: none)
  std::vector<double> failed_for_s(double end_s) const;  // robot i's time failed up to end_s
  // Robot i is failed (powered off) and no event still to come recovers it: it can do nothing
  // more in this run.
  bool failed_for_good(int robot) const;

 private:
  mutable std::mutex mutex_;  // the World thread writes, the host thread takes rounds
  Scenario scenario_;
  MissionTracker tracker_;
  std::size_t next_event_ = 0;            // events before it have happened
  std::optional<std::vector<Cell>> due_;  // a round for the host to send
  std::vector<int> decisions_at_round_;   // robot i's ended decisions when the last round began
  double round_at_s_ = 0;                 // when the last round was handed to the host
  double last_tick_s_ = -1;               // the previous tick (appearances since then)
  bool change_pending_ = false;           // on-change: appear/cancel/fail/recover not acted on
  bool stop_due_ = false;                 // on-change: a STOP for the host to send
  int interruptions_ = 0;                 // STOPs that flushed robots mid-motion
  int served_at_round_ = 0;               // targets served when the last round was handed
  std::vector<maps::Point2> truth_at_round_;    // robots' ground truth then (empty: no round yet)
  int still_rounds_ = 0;                  // rounds in a row that changed nothing
  double still_since_s_ = -1;             // when the latest such round was seen to be still
  int served_count() const;               // targets served so far
  // The round rule's last check: true when the last round served a target, moved a robot or
  // the mission changed since; else true only once the back-off wait has passed.
  bool round_changed_something(double now_s, const std::vector<RobotTick>& robots);
  // on-change: interrupt the team if a change is pending and it is busy (deciding, driving).
  void interrupt_if_changed(const std::vector<agents::AgentPhase>& phases);
  std::vector<std::optional<double>> failed_since_;  // robot i failed then (null: working)
  std::vector<std::optional<double>> first_failed_;  // robot i's first failure
  std::vector<double> failed_total_;                 // robot i's finished failed spans

  // autonomous (mission_autonomous.cc): a TAR for the host when the known targets change
  void autonomous_tick(double now_s, bool recovered);
  std::optional<std::vector<Cell>> tar_due_;  // a TAR for the host to send
  int tar_appeared_ = -1;                     // targets appeared when the last TAR was due
  int tar_cancelled_ = 0;                     // targets cancelled then
};

}  // namespace garcia::episode
