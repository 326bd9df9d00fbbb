// The ground truth of a mission (docs/missions.md): which targets have appeared, which are
// served (a robot whose decision sent it there ended its motion with its ground-truth centre
// within the serve radius of the cell centre and stayed there for the target's service_s) or
// cancelled, and which are open. Fed once per tick with what the robots are doing; pure data,
// so tests drive it without physics.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "episode/scenario.h"
#include "maps/grid.h"

namespace garcia::episode {

// What the tracker reads of one robot at a tick.
struct RobotTick {
  maps::Point2 truth;                     // ground-truth centre (metres)
  bool moving = false;              // driving (behaviours queued or being flushed)
  int decisions = 0;                // decisions it has ended so far
  std::optional<Cell> last_target;  // the cell its last ended decision sent it to
  double last_motion_end_s = -1;    // when that decision's motion ended (-1: it never moved)
};

// One target's state.
struct TargetState {
  std::optional<double> served_s;     // service complete (null: not served)
  int served_by = -1;                 // the robot that served it
  std::optional<double> cancelled_s;  // cancelled by an event
};

class MissionTracker {
 public:
  MissionTracker(const Scenario& s, const maps::GridSpec& grid);  // every target open or not yet known

  void update(double now_s, const std::vector<RobotTick>& robots);  // one tick, robots by index
  void cancel(int target, double at_s);                             // a cancel event
  bool appeared(int target, double now_s) const;  // known by now (appear_s <= now)
  // Scenario indices of the targets appeared by `now_s`, neither served nor cancelled.
  std::vector<int> open_targets(double now_s) const;
  bool all_done() const;         // every target served or cancelled
  bool service_pending() const;  // a robot is holding a target for its service_s now
  const std::vector<TargetState>& targets() const { return targets_; }
  int index_of(const Cell& c) const;  // scenario index of the target in cell c, -1 none
  // "targets 2 (3, 4), 5 (1, 1) open" style list of what is neither served nor cancelled.
  std::string describe_open() const;

 private:
  struct Watch {         // a robot holding a target after its motion
    int decision = 0;    // decisions ended when it began (the decision watched)
    int target = -1;     // the target held, -1: none
    double since_s = 0;  // when its motion ended
  };
  std::vector<Cell> cells_;
  std::vector<TargetTiming> timing_;
  double radius_m_;
  maps::GridSpec grid_;
  std::vector<TargetState> targets_;
  std::vector<Watch> watch_;  // per robot
};

}  // namespace garcia::episode
