// MissionDriver under replan autonomous (docs/missions.md): the built-in host is only the
// source of tasks. After its setup script it never sends BEGIN; it sends TAR with the open
// targets (ground truth) whenever a target appears or is cancelled, or a robot recovers (a
// robot that was off missed the DONE messages of its peers), and the robots start their rounds
// themselves.
#include "episode/mission_driver.h"
#include "episode/mission_json.h"

namespace garcia::episode {

void MissionDriver::autonomous_tick(double now_s, bool recovered) {
  int appeared = 0, cancelled = 0;
  for (std::size_t j = 0; j < scenario_.targets.size(); ++j) {
    appeared += tracker_.appeared(static_cast<int>(j), now_s) ? 1 : 0;
    cancelled += tracker_.targets()[j].cancelled_s ? 1 : 0;
  }
  // The setup script's TAR carries the targets known at 0.
  if (tar_appeared_ < 0) tar_appeared_ = static_cast<int>(initial_targets().size());
  if (appeared == tar_appeared_ && cancelled == tar_cancelled_ && !recovered) return;
  tar_appeared_ = appeared;
  tar_cancelled_ = cancelled;
  std::vector<Cell> cells;
  for (int j : tracker_.open_targets(now_s))
    cells.push_back(scenario_.targets[static_cast<std::size_t>(j)]);
  // Nothing open (the last open target was cancelled): a TAR cannot be empty, none is sent.
  if (cells.empty()) return;
  tar_due_ = cells;  // replaces one the host has not taken yet
}

std::optional<std::vector<Cell>> MissionDriver::take_tar() {
  std::lock_guard<std::mutex> lock(mutex_);
  std::optional<std::vector<Cell>> out;
  out.swap(tar_due_);
  return out;
}

}  // namespace garcia::episode
