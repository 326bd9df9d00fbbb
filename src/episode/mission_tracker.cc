#include "episode/mission_tracker.h"

#include <algorithm>
#include <cmath>

namespace garcia::episode {

MissionTracker::MissionTracker(const Scenario& s, const maps::GridSpec& grid)
    : cells_(s.targets), radius_m_(serve_radius(s)), grid_(grid), targets_(s.targets.size()) {
  for (std::size_t j = 0; j < s.targets.size(); ++j) timing_.push_back(timing_of(s, j));
  watch_.resize(s.robots.size());
}

int MissionTracker::index_of(const Cell& c) const {
  const auto it = std::find(cells_.begin(), cells_.end(), c);
  return it == cells_.end() ? -1 : static_cast<int>(it - cells_.begin());
}

bool MissionTracker::appeared(int target, double now_s) const {
  return timing_.at(static_cast<std::size_t>(target)).appear_s <= now_s;
}

void MissionTracker::update(double now_s, const std::vector<RobotTick>& robots) {
  for (std::size_t i = 0; i < robots.size() && i < watch_.size(); ++i) {
    const RobotTick& r = robots[i];
    Watch& w = watch_[i];
    if (r.decisions > w.decision) {  // a decision ended since: watch its target, if it moved
      w.decision = r.decisions;
      w.target = -1;
      if (r.last_target && r.last_motion_end_s >= 0) {
        const int j = index_of(*r.last_target);
        if (j >= 0) {
          w.target = j;
          w.since_s = r.last_motion_end_s;
        }
      }
    }
    if (w.target < 0) continue;
    TargetState& t = targets_[static_cast<std::size_t>(w.target)];
    if (t.served_s || t.cancelled_s) {  // someone else served it, or it was cancelled
      w.target = -1;
      continue;
    }
    const Cell c = cells_[static_cast<std::size_t>(w.target)];
    const maps::Point2 centre = grid_.cell_center(c.row, c.col);
    const bool inside = std::hypot(r.truth.x - centre.x, r.truth.y - centre.y) <= radius_m_;
    if (r.moving || !inside) {  // left (or never reached) the cell before its service was done
      w.target = -1;
      continue;
    }
    const double done_s = w.since_s + timing_[static_cast<std::size_t>(w.target)].service_s;
    if (now_s + 1e-9 >= done_s) {
      t.served_s = done_s;
      t.served_by = static_cast<int>(i);
      w.target = -1;
    }
  }
}

void MissionTracker::cancel(int target, double at_s) {
  TargetState& t = targets_.at(static_cast<std::size_t>(target));
  if (!t.served_s && !t.cancelled_s) t.cancelled_s = at_s;
}

std::vector<int> MissionTracker::open_targets(double now_s) const {
  std::vector<int> out;
  for (std::size_t j = 0; j < targets_.size(); ++j) {
    const TargetState& t = targets_[j];
    if (!t.served_s && !t.cancelled_s && appeared(static_cast<int>(j), now_s)) {
      out.push_back(static_cast<int>(j));
    }
  }
  return out;
}

bool MissionTracker::all_done() const {
  return std::all_of(targets_.begin(), targets_.end(),
                     [](const TargetState& t) { return t.served_s || t.cancelled_s; });
}

bool MissionTracker::service_pending() const {
  return std::any_of(watch_.begin(), watch_.end(), [](const Watch& w) { return w.target >= 0; });
}

std::string MissionTracker::describe_open() const {
  std::string out;
  for (std::size_t j = 0; j < targets_.size(); ++j) {
    if (targets_[j].served_s || targets_[j].cancelled_s) continue;
    out += (out.empty() ? "" : ", ") + std::to_string(j) + " (" + std::to_string(cells_[j].row) +
           ", " + std::to_string(cells_[j].col) + ")";
  }
  return out.empty() ? "no target open" : "open targets " + out;
}

}  // namespace garcia::episode
