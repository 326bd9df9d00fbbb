// The time model of team planning (docs/motion.md, "prioritized"): time in slots, how long each
// behaviour takes (the trapezoidal profile of physics/motion_profile.h) and which cells a robot
// covers while it acts. A robot covers a cell while its centre is less than one step from that
// cell's centre, so a move covers the cell it leaves and the cell it enters; a diagonal step also
// covers the two side cells it passes between while it is between the two centres.
#pragma once

#include <map>
#include <utility>
#include <vector>

#include "core/cell.h"
#include "maps/compass.h"

namespace garcia::plan {

// One timed behaviour of a team plan. Times are slots [begin, end); a behaviour whose exact
// duration is shorter than its slots is followed by a wait for the rest (the plan waits, so that
// the robot keeps to its schedule).
struct TimedAction {
  enum class Kind { kWait, kPivot, kMove };
  Kind kind = Kind::kWait;  // what the robot does
  Cell from;           // the cell it starts in
  int heading = 0;          // heading during / after it (0 = N ... 7 = NW)
  int cells = 0;            // kMove: cells driven straight ahead
  double value = 0;         // kPivot: radians (counter-clockwise +); kMove: metres
  double seconds = 0;       // exact duration (kWait: the slots)
  int begin = 0, end = 0;   // slots
};

// Slot offsets, from the start of a run of n cells, during which each of its cells is covered.
struct RunSpan {
  int slots = 0;                          // the run's duration in slots (rounded up)
  std::vector<std::pair<int, int>> cell;  // n+1 entries: cell j (0 = start) [begin, end)
  std::vector<std::pair<int, int>> side;  // n entries: side cells of step j -> j+1 (diagonals)
};

// One cell covered during [begin, end) slots.
struct Covered {
  Cell cell;
  int begin = 0, end = 0;
};

class MotionTiming {
 public:
  // Cell edge (metres), cruise speed (m/s), acceleration (m/s^2), slot length (s); all > 0.
  MotionTiming(double square, double speed, double accel, double slot_s);
  double slot_s() const { return slot_s_; }        // seconds per slot
  double speed() const { return speed_; }          // cruise speed, m/s
  int slots(double seconds) const;                 // whole slots covering `seconds` (rounded up)
  double move_seconds(double metres) const;        // rest-to-rest drive of that length
  double pivot_seconds(double radians) const;      // pivot: each wheel drives |radians| * track / 2
  const RunSpan& run(int n, bool diagonal) const;  // cached per (n, diagonal)
  // Every cell the action covers and when (waits and pivots: their cell for the action).
  std::vector<Covered> covered(const TimedAction& a) const;

 private:
  double square_, speed_, accel_, slot_s_;
  mutable std::map<std::pair<int, bool>, RunSpan> runs_;  // cache of run()
};

}  // namespace garcia::plan
