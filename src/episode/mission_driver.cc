#include "episode/mission_driver.h"

#include <stdexcept>

#include "episode/mission_json.h"

namespace garcia::episode {

namespace {

// A robot that ignored the last round (lost its BEGIN) does not hold the next one back longer
// than this past its silence timeout.
constexpr double kRoundSlackS = 5.0;

}  // namespace

void check_mission_support(const Scenario& s) {
  const Replan r = s.mission.replan;
  if (r == Replan::kOnChange) {
    throw std::invalid_argument(std::string("scenario: mission.replan: '") + to_string(r) +
                                "' is not run by this build yet; use none, on-idle or autonomous");
  }
  for (std::size_t i = 0; i < s.events.size(); ++i) {
    const EventKind k = s.events[i].kind;
    if (k == EventKind::kStall || k == EventKind::kLoss) {
      throw std::invalid_argument("scenario: " + index_path("events", i) + ".kind: '" +
                                  to_string(k) +
                                  "' events are not run by this build yet (fail, recover and "
                                  "cancel are)");
    }
  }
}

MissionDriver::MissionDriver(const Scenario& s, const GridSpec& grid)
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
    } else if (e.kind == EventKind::kFail && r < failed_since_.size()) {
      failed_since_[r] = now_s;
      if (!first_failed_[r]) first_failed_[r] = now_s;
      robot_events.push_back(e);
    } else if (e.kind == EventKind::kRecover && r < failed_since_.size() && failed_since_[r]) {
      failed_total_[r] += now_s - *failed_since_[r];
      failed_since_[r].reset();
      decisions_at_round_[r] = -1;  // back and idle: it does not hold the next round
      recovered = true;
      robot_events.push_back(e);
    }
  }
  tracker_.update(now_s, robots);
  if (scenario_.mission.replan == Replan::kAutonomous) autonomous_tick(now_s, recovered);
  if (scenario_.mission.replan != Replan::kOnIdle || due_) return robot_events;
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
  std::vector<Cell> cells;
  for (int j : open) cells.push_back(scenario_.targets[static_cast<std::size_t>(j)]);
  due_ = cells;
  for (std::size_t i = 0; i < robots.size() && i < decisions_at_round_.size(); ++i) {
    decisions_at_round_[i] = robots[i].decisions;
  }
  round_at_s_ = now_s;
  return robot_events;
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
