// One simulated Garcia: RobotHardware implemented on MuJoCo. Agents call the RobotHardware
// methods from their own threads; commands go to an inbox and take effect at the World's
// next control tick (pre_step), sensors are refreshed after the physics steps (post_step).
//
// Behaviours: move/pivot follow a trapezoidal profile (cruise speed, acceleration limit) per
// wheel, closed loop on the quantized encoders (command = profile speed + gain * position
// error); wheels runs the two wheels at given speeds for a time. A behaviour ends NORMAL when
// its profile is done and both wheels are within tolerance; STALL when a wheel lags its
// profile by more than stall_error; FALL_LEFT/RIGHT when an edge detector (both at the front)
// sees no floor, except in a backward move, which is how a robot backs off an edge;
// a ranger status when a reading is non-zero and below that ranger's threshold (front rangers
// while driving forward, rear while backward, side ones while moving at all). On any failure
// the wheels brake (stop_decel) and the rest of the queue ends WONTEXECUTE. A new move/pivot
// starts only once the wheels are commanded to rest. The world (an episode's stall event) may
// block the wheels: a jam holds both hinges (physics/wheel_motor.h, wheel_brake_torque), the
// body really does not move, and its behaviours end as they would on the hardware: a move or
// pivot that falls behind its profile ends STALL.
#pragma once

#include <mujoco/mujoco.h>

#include <array>
#include <deque>
#include <mutex>
#include <optional>
#include <string>
#include <variant>

#include "core/rng.h"
#include "physics/ir_model.h"
#include "physics/motion_profile.h"
#include "physics/ray_caster.h"
#include "physics/robot_hardware.h"
#include "physics/scene_builder.h"

namespace garcia {

// Parameters of the simulated hardware (defaults: the Garcia facts of README.md, "The Garcia
// model", and marked estimates).
struct BodyConfig {
  double wheel_diameter = 0.1016;  // m (4 in); also used by odometry
  double track = 0.1778;           // m between the wheel contact points
  int ticks_per_rev = 3648;        // encoder pulses per wheel revolution (thesis)
  double default_speed = 0.20;     // m/s cruise speed (Garcia default)
  double max_speed = 0.40;         // m/s (Garcia maximum)
  double accel = 0.5;              // m/s^2 profile acceleration (estimate)
  double stop_decel = 2.0;         // m/s^2 braking after a failure or a wheels behaviour
  double position_gain = 8.0;      // 1/s encoder position feedback
  double done_tolerance = 0.0001;  // m per wheel to call a move/pivot done (~1 encoder tick)
  double settle_timeout = 1.0;     // s after the profile before giving up settling
  double stall_error = 0.03;       // m lag behind the profile that means STALL
  double brake_torque = 2.0;       // N m a blocked wheel's jam holds (estimate; motor: 0.35)
  double brake_return_s = 0.02;    // s over which a jam pulls a wheel back to its held angle
  double edge_drop = 0.03;         // m: no surface this far below an edge sensor = no floor
  IrModel ir;                      // range-finder semantics and noise
  double ranger_ray = 0.5;         // m cast length for rangers (>= ir.max_range)
};

class GarciaBody final : public RobotHardware {
 public:
  // `index` is the robot's place in scene.robots; `rng` its own noise stream.
  GarciaBody(const mjModel* m, const RobotIds& ids, int index, const BodyConfig& config, Rng rng);

  // --- RobotHardware (any thread) ---
  std::uint64_t queue_move(double metres) override;
  std::uint64_t queue_pivot(double radians) override;
  std::uint64_t queue_wheels(double left_mps, double right_mps, double seconds) override;
  void flush() override;
  bool idle() const override;
  std::vector<BehaviorResult> take_results() override;
  bool has_results() const override;
  void set_speed(double mps) override;
  double speed() const override;
  void set_ranger_threshold(Ranger r, double metres) override;
  std::array<double, kNumRangers> rangers() const override;
  std::array<bool, 2> edges() const override;
  std::array<std::int64_t, 2> encoders() const override;
  Pose2 odometry() const override;
  void reset_odometry(const Pose2& pose) override;
  bool place(const Pose2& pose) override;
  std::string name() const override;

  // --- the world's side (any thread): not part of what an agent sees ---
  // Block (true) or free both wheels, from the next control tick: a jam holds them at the
  // angles they have then (a stall event). The body reports what follows, as the Garcia does.
  void set_wheels_blocked(bool blocked);
  bool wheels_blocked() const;  // as last set

  // --- World thread only ---
  void pre_step(mjData* d, SimNanos now, double dt);  // apply the inbox, run the controller
  // Before every physics step: the wheel servo torques into qfrc_applied (no-op when the scene
  // drives the wheels with MuJoCo actuators instead).
  void apply_motors(mjData* d) const;
  // Read encoders/edges (and rangers if `rangers_due`), update odometry and behaviours.
  void post_step(const mjData* d, RayCaster& rays, bool rangers_due, SimNanos now);
  const RobotIds& ids() const { return ids_; }  // model ids of this robot
  int index() const { return index_; }          // place in the scene
  // A tiled world hands the robot to another tile's model: its ids there (the name and start
  // are kept) and its place in that tile's robot list (what its own rays ignore).
  void rebind(const mjModel* m, const RobotIds& ids, int slot);
  int slot() const { return slot_; }  // place in its model's robot list (= index untiled)

 private:
  struct Behavior {                           // a queued or running behaviour
    std::uint64_t id = 0;                     // handed to the agent
    BehaviorKind kind = BehaviorKind::kMove;  // move / pivot / wheels
    double param = 0;                         // m, rad or s
    double left = 0, right = 0;               // wheels: target speeds, m/s
    SimNanos started = -1;                    // sim time it began
  };
  struct Flush {};  // inbox marker for flush()
  struct Place {
    Pose2 pose;
  };  // inbox marker for place()
  using Command = std::variant<Behavior, Flush, Place>;

  std::uint64_t enqueue(BehaviorKind kind, double param, double l, double r);  // any thread
  void start(Behavior& b, SimNanos now);                 // begin the front of the queue
  void finish(BehaviorStatus s, SimNanos now);           // end the running one
  void fail_queue(BehaviorStatus s, SimNanos now);       // the rest of the queue ends with s
  double wheel_travel(const mjData* d, int side) const;  // metres from quantized ticks

  const mjModel* m_;        // the model (not owned)
  RobotIds ids_;            // its ids
  int index_;               // its index
  int slot_;                // its place in the model's robot list (rays ignore its geoms)
  const std::string name_;  // its name (any thread; ids_ changes when a tile hands it over)
  BodyConfig cfg_;          // parameters
  Rng rng_;                 // ranger noise
  double metres_per_tick_;  // pi * D / ticks_per_rev

  mutable std::mutex mu_;                        // guards everything below
  std::deque<Command> inbox_;                    // commands not yet applied
  std::deque<Behavior> queue_;                   // waiting behaviours
  std::optional<Behavior> running_;              // the running behaviour
  std::vector<BehaviorResult> results_;          // finished, not yet taken
  std::uint64_t next_id_ = 1;                    // next behaviour id
  double speed_;                                 // cruise speed, m/s
  std::array<double, kNumRangers> threshold_{};  // 0 = trigger disabled
  std::array<double, kNumRangers> rangers_{};    // last readings
  std::array<bool, 2> edges_{};                  // last edge readings
  std::array<std::int64_t, 2> ticks_{};          // last encoder counts
  Pose2 odom_;                                   // dead-reckoned pose
  // Controller state (World thread, under mu_ too for simplicity).
  MotionProfile profile_;           // move/pivot profile
  std::array<double, 2> sign_{};    // per wheel direction of the profile
  std::array<double, 2> s0_{};      // wheel travel at the start of the behaviour
  std::array<double, 2> sref_{};    // wheels: integrated position reference
  std::array<double, 2> vref_{};    // current reference speed per wheel, m/s
  std::array<double, 2> cmd_{};     // last commanded wheel speed, m/s
  std::array<double, 2> target_{};  // servo target per wheel, rad/s (cmd_ / wheel radius)
  std::array<double, 2> travel_{};  // wheel travel at the last post_step
  bool blocked_ = false;            // set_wheels_blocked: asked for
  // World thread only (pre_step writes, apply_motors reads): the jam in force.
  bool brake_on_ = false;         // the wheels are held
  std::array<double, 2> hold_{};  // hinge angles they are held at, rad
};

}  // namespace garcia
