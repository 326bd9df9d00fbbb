// For headless demos and benchmarks (`arena demo`, `arena bench physics`, not used by agents): a
// patrol that keeps a robot driving small squares through RobotHardware. Robots are spread
// over the grid by physics/placements.h.
#pragma once

#include <map>
#include <string>

#include "physics/robot_hardware.h"

namespace garcia::cli {

// Drives a square of `side` metres (move, pivot -pi/2, four times), again and again.
class SquarePatrol {
 public:
  explicit SquarePatrol(double side = 0.5) : side_(side) {}  // side length, metres
  // Collects finished behaviours and, when the robot is idle, queues the next leg.
  void update(RobotHardware& hw);
  const std::map<std::string, int>& statuses() const { return statuses_; }  // count per status
  int legs() const { return legs_; }                                        // legs queued

 private:
  double side_;                          // metres
  int legs_ = 0;                         // legs queued so far
  std::map<std::string, int> statuses_;  // e.g. {"NORMAL": 12}
};

}  // namespace garcia::cli
