// Helpers for headless demos and benchmarks (not used by agents): spread N robots over a
// grid, and a patrol that keeps a robot driving small squares through RobotHardware.
#pragma once

#include <map>
#include <string>
#include <vector>

#include "maps/grid.h"
#include "physics/robot_hardware.h"
#include "physics/scene_builder.h"

namespace garcia {

// N placements on distinct cells spread evenly over the grid, facing North, leaving the
// cell to the North and East of each free where the grid allows (room for a square).
// Throws std::invalid_argument if the grid has fewer than n cells.
std::vector<RobotPlacement> spread_placements(const maps::GridSpec& grid, int n);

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

}  // namespace garcia
