// The robot's body as an agent sees it: shaped like the Acroname Garcia API (queue behaviours,
// flush, idle, read rangers and encoders). physics/ implements it on MuJoCo; a driver for a
// real Garcia could implement it over the Garcia API. Agents never see mjData.
//
// Frames: world x points East, y North, yaw counter-clockwise from East (North = +pi/2).
// All methods are thread-safe: agents call them from their own threads; the simulation applies
// queued commands at its next control tick.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "core/sim_time.h"

namespace garcia {

// Behaviour completion codes of the Garcia API (values as the API defines them).
enum class BehaviorStatus : int {
  kNormal = 0x00,       // completed as asked
  kStall = 0x01,        // wheels stalled (pushing against something)
  kFrontLeft = 0x02,    // front-left range finder closer than its threshold
  kFrontRight = 0x03,   // front-right range finder closer than its threshold
  kRearLeft = 0x04,     // rear-left range finder
  kRearRight = 0x05,    // rear-right range finder
  kSideLeft = 0x08,     // side-left range finder
  kSideRight = 0x09,    // side-right range finder
  kFallLeft = 0x10,     // left edge detector saw no floor
  kFallRight = 0x11,    // right edge detector saw no floor
  kAbort = 0x12,        // ended by a flush while running
  kNotExecuted = 0x13,  // never started
  kWontExecute = 0x14,  // dropped because an earlier behaviour in the queue failed
};
const char* to_string(BehaviorStatus s);  // "NORMAL", "STALL", "FRONT_LEFT", ...

enum class BehaviorKind { kMove, kPivot, kWheels };  // the queued primitives

// One finished behaviour, as reported back to the agent.
struct BehaviorResult {
  std::uint64_t id = 0;                     // the id returned when it was queued
  BehaviorKind kind = BehaviorKind::kMove;  // what it was
  double param = 0;                         // metres (move), radians (pivot), seconds (wheels)
  BehaviorStatus status = BehaviorStatus::kNormal;  // how it ended
  SimNanos started = -1;                            // sim time it began (-1: never)
  SimNanos ended = 0;                               // sim time it ended
};

// The six IR range finders, in the order the Garcia API numbers them.
enum class Ranger : int { kFrontLeft, kFrontRight, kSideLeft, kSideRight, kRearLeft, kRearRight };
inline constexpr int kNumRangers = 6;  // count of Ranger values

struct Pose2 {
  double x = 0;    // metres, East
  double y = 0;    // metres, North
  double yaw = 0;  // radians, counter-clockwise from East
};

class RobotHardware {
 public:
  virtual ~RobotHardware() = default;

  // --- behaviours (Garcia: garcia.queueBehavior / flushQueuedBehaviors / getNumber("idle")) ---
  virtual std::uint64_t queue_move(double metres) = 0;    // straight; negative = backward
  virtual std::uint64_t queue_pivot(double radians) = 0;  // in place; positive = CCW
  virtual std::uint64_t queue_wheels(double left_mps, double right_mps, double seconds) = 0;
  virtual void flush() = 0;       // running one ends ABORT, queued ones WONTEXECUTE
  virtual bool idle() const = 0;  // nothing running and nothing queued
  virtual std::vector<BehaviorResult> take_results() = 0;  // finished since the last call
  // Something for take_results() now (does not take it). Default: "maybe", always true.
  virtual bool has_results() const { return true; }

  // --- settings ---
  virtual void set_speed(double mps) = 0;  // cruise speed for move/pivot, clamped to max
  virtual double speed() const = 0;        // current cruise speed (default 0.20 m/s)
  // Range-finder distance below which a running behaviour ends with that ranger's status;
  // 0 disables the trigger for that ranger.
  virtual void set_ranger_threshold(Ranger r, double metres) = 0;

  // --- sensors ---
  virtual std::array<double, kNumRangers> rangers() const = 0;  // metres; 0 = nothing in range
  virtual std::array<bool, 2> edges() const = 0;             // {left, right}: true = no floor below
  virtual std::array<std::int64_t, 2> encoders() const = 0;  // {left, right} ticks, cumulative
  virtual Pose2 odometry() const = 0;                        // dead-reckoned pose from the encoders
  virtual void reset_odometry(const Pose2& pose) = 0;        // e.g. after the host says LOC

  // --- simulation only ---
  // Put the body at `pose` (the host's LOC places a simulated robot, docs/protocol.md); also resets
  // odometry to it. A real Garcia cannot be moved by software: returns false.
  virtual bool place(const Pose2& pose) = 0;
  virtual std::string name() const = 0;  // e.g. "r0"
};

}  // namespace garcia
