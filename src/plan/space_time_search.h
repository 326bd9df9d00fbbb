// One robot's search of cooperative A*: the earliest arrival at its target over (cell, heading,
// time slot), waiting in place, pivoting to any compass point, or driving straight ahead up to
// kMaxRun cells, without meeting a reservation of the robots planned before it; it arrives only
// when it can stay on the target for ever. Deterministic: ties go to the latest time, then to
// the state found first.
#pragma once

#include <string>
#include <vector>

#include "plan/grid_search.h"
#include "plan/reservation_table.h"
#include "plan/space_time.h"

namespace garcia::plan {

inline constexpr int kMaxRun = 16;                 // longest straight move tried in one step
inline constexpr int kMaxSearchNodes = 1'000'000;  // states one search may create before it stops

struct SpaceTimeQuery {
  const MoveRules* rules = nullptr;         // static map, cells to avoid, robots standing
  const ReservationTable* table = nullptr;  // the robots planned before
  const MotionTiming* timing = nullptr;     // durations and slots
  Cell start, target;                  // cells
  double start_yaw = 0;                     // real heading at slot 0
  int horizon = 0;                          // no action may end after this slot
};

struct SpaceTimeResult {
  bool found = false;
  std::vector<TimedAction> actions;  // in order, from slot 0 (none: already there)
  int arrival = 0;                   // slot from which the robot stays on its target
  std::string why;                   // when not found
};

SpaceTimeResult space_time_search(const SpaceTimeQuery& q);

}  // namespace garcia::plan
