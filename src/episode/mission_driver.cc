#include "episode/mission_driver.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "episode/mission_json.h"

namespace garcia::episode {

namespace {

// A robot that ignored the last round (lost its BEGIN) does not hold the next one back longer
// than this past its silence timeout.
constexpr double kRoundSlackS = 5.0;
// A round after which no robot moved further than this and nothing was served changed nothing
// (a robot whose odometry believes it is on a target it is not on decides the same again):
// the next one waits 1, 2, 4 ... up to kIdleBackoffMaxS seconds, so such a mission does not
// run a round every tick to its time limit. Any change of the mission resets the wait.
constexpr double kStillM = 0.05;
constexpr double kIdleBackoffMaxS = 32.0;

}  // namespace

MissionDriver::MissionDriver(const Scenario& s, const maps::GridSpec& grid)
    : scenario_(s),
      tracker_(s, grid),
      decisions_at_round_(s.robots.size(), 0),
      failed_since_(s.robots.size()),
      first_failed_(s.robots.size()),
      failed_total_(s.robots.size(), 0.0) {}

std::vector<Cell> MissionDriver::initial_targets() const {
  std::vector<Cell> out;
  for (std::size_t j = 0; j < scenario_.targets.size(); ++j) {
    if (timing_of(scenario_, j).appear_s <= 0) out.push_back(scenario_.targets[j]);
  }
  return out;
}

bool MissionDriver::failed_for_good(int robot) const {
  std::lock_guard<std::mutex> lock(mutex_);
  const std::size_t r = static_cast<std::size_t>(robot);
  if (r >= failed_since_.size() || !failed_since_[r]) return false;
  for (std::size_t k = next_event_; k < scenario_.events.size(); ++k) {
    const EventSpec& e = scenario_.events[k];
    if (e.kind == EventKind::kRecover && e.robot == robot) return false;
  }
  return true;
}

std::vector<EventSpec> MissionDriver::on_tick(double now_s, const std::vector<RobotTick>& robots,
                                              const std::vector<agents::AgentPhase>& phases) {
  std::lock_guard<std::mutex> lock(mutex_);
  std::vector<EventSpec> robot_events;
  bool recovered = false;
  while (next_event_ < scenario_.events.size() && scenario_.events[next_event_].at_s <= now_s) {
    const EventSpec& e = scenario_.events[next_event_++];
    const std::size_t r = static_cast<std::size_t>(e.robot);
    if (e.kind == EventKind::kCancel) {
      tracker_.cancel(e.target, e.at_s);
      change_pending_ = true;
    } else if (e.kind == EventKind::kFail && r < failed_since_.size()) {
      change_pending_ = true;
      failed_since_[r] = now_s;
      if (!first_failed_[r]) first_failed_[r] = now_s;
      robot_events.push_back(e);
    } else if (e.kind == EventKind::kRecover && r < failed_since_.size() && failed_since_[r]) {
      failed_total_[r] += now_s - *failed_since_[r];
      failed_since_[r].reset();
      decisions_at_round_[r] = -1;  // back and idle: it does not hold the next round
      change_pending_ = true;
      recovered = true;
      robot_events.push_back(e);
    }
  }
  for (std::size_t j = 0; j < scenario_.targets.size(); ++j) {  // a target became known
    const double at = timing_of(scenario_, j).appear_s;
    if (at > 0 && at > last_tick_s_ && at <= now_s) change_pending_ = true;
  }
  last_tick_s_ = now_s;
  tracker_.update(now_s, robots);
  const Replan replan = scenario_.mission.replan;
  if (replan == Replan::kAutonomous) autonomous_tick(now_s, recovered);
  if (replan == Replan::kOnChange) interrupt_if_changed(phases);
  if ((replan != Replan::kOnIdle && replan != Replan::kOnChange) || due_ || stop_due_) {
    return robot_events;
  }
  const std::vector<int> open = tracker_.open_targets(now_s);
  if (open.empty() || tracker_.service_pending()) return robot_events;
  const double slack = scenario_.mission.silence_timeout_s + kRoundSlackS;
  for (std::size_t i = 0; i < robots.size() && i < phases.size(); ++i) {
    if (i < failed_since_.size() && failed_since_[i]) continue;  // switched off: not waited for
    // Waiting for targets (a BEGIN came before any was known) takes the next TAR as it is.
    if (phases[i] == agents::AgentPhase::kWaitSetup) continue;
    if (phases[i] != agents::AgentPhase::kIdle) return robot_events;  // deciding or driving
    const bool ended = robots[i].decisions > decisions_at_round_[i];
    if (!ended && now_s < round_at_s_ + slack) return robot_events;
  }
  if (!round_changed_something(now_s, robots)) return robot_events;
  std::vector<Cell> cells;
  for (int j : open) cells.push_back(scenario_.targets[static_cast<std::size_t>(j)]);
  due_ = cells;
  served_at_round_ = served_count();
  truth_at_round_.clear();
  for (const RobotTick& t : robots) truth_at_round_.push_back(t.truth);
  for (std::size_t i = 0; i < robots.size() && i < decisions_at_round_.size(); ++i) {
    decisions_at_round_[i] = robots[i].decisions;
  }
  round_at_s_ = now_s;
  change_pending_ = false;  // the new round sees the change
  return robot_events;
}

int MissionDriver::served_count() const {
  int n = 0;
  for (const TargetState& t : tracker_.targets()) n += t.served_s ? 1 : 0;
  return n;
}

bool MissionDriver::round_changed_something(double now_s, const std::vector<RobotTick>& robots) {
  if (truth_at_round_.empty()) return true;  // the script's first round: nothing to compare
  bool moved = served_count() > served_at_round_ || change_pending_;
  for (std::size_t i = 0; i < robots.size() && i < truth_at_round_.size() && !moved; ++i) {
    const maps::Point2 a = robots[i].truth, b = truth_at_round_[i];
    moved = std::hypot(a.x - b.x, a.y - b.y) > kStillM;
  }
  if (moved) {
    still_rounds_ = 0;
    return true;
  }
  if (still_since_s_ < round_at_s_) {  // first look at this still round: set its wait
    still_since_s_ = now_s;
    ++still_rounds_;
  }
  const double wait = std::min(kIdleBackoffMaxS, std::pow(2.0, still_rounds_ - 1));
  return now_s >= still_since_s_ + wait;
}

void MissionDriver::interrupt_if_changed(const std::vector<agents::AgentPhase>& phases) {
  if (!change_pending_ || stop_due_ || due_) return;
  // A robot holding a target for its service_s is not cut short: the change waits for it.
  if (tracker_.service_pending()) return;
  bool busy = false, in_motion = false;
  for (std::size_t i = 0; i < phases.size(); ++i) {
    if (i < failed_since_.size() && failed_since_[i]) continue;  // switched off
    const agents::AgentPhase p = phases[i];
    if (p == agents::AgentPhase::kIdle || p == agents::AgentPhase::kWaitSetup) continue;
    busy = true;
    if (p == agents::AgentPhase::kMoving || p == agents::AgentPhase::kServing ||
        p == agents::AgentPhase::kStopping) {
      in_motion = true;
    }
  }
  // A team at rest decides again by the round rule (on_tick) without being stopped.
  if (!busy) return;
  stop_due_ = true;
  change_pending_ = false;
  if (in_motion) ++interruptions_;
}

bool MissionDriver::take_stop() {
  std::lock_guard<std::mutex> lock(mutex_);
  const bool out = stop_due_;
  stop_due_ = false;
  return out;
}

int MissionDriver::interruptions() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return interruptions_;
}

std::vector<std::optional<double>> MissionDriver::failed_s() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return first_failed_;
}

std::vector<double> MissionDriver::failed_for_s(double end_s) const {
  std::lock_guard<std::mutex> lock(mutex_);
  std::vector<double> out = failed_total_;
  for (std::size_t i = 0; i < out.size(); ++i) {
    if (failed_since_[i]) out[i] += end_s - *failed_since_[i];
  }
  return out;
}

std::optional<std::vector<Cell>> MissionDriver::take_round() {
  std::lock_guard<std::mutex> lock(mutex_);
  std::optional<std::vector<Cell>> out;
  out.swap(due_);
  return out;
}

bool MissionDriver::finished() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return tracker_.all_done();
}

bool MissionDriver::service_pending() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return tracker_.service_pending();
}

MissionTracker MissionDriver::tracker() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return tracker_;
}

}  // namespace garcia::episode
