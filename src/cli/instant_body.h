// A body whose behaviours complete at once (`arena agent --body none`): for protocol work with
// no physics. Moves and pivots update an ideal pose exactly, encoders follow from the wheel
// geometry, rangers see nothing, the floor never ends. Thread-safe like every RobotHardware.
#pragma once

#include <mutex>
#include <string>
#include <vector>

#include "core/sim_clock.h"
#include "physics/garcia_body.h"
#include "physics/robot_hardware.h"

namespace garcia::cli {

class InstantBody final : public RobotHardware {
 public:
  // `clock` stamps the results (must outlive the body); `geometry` gives wheels and track.
  InstantBody(std::string name, const SimClock& clock, BodyConfig geometry = {});

  std::uint64_t queue_move(double metres) override;    // done at once, NORMAL
  std::uint64_t queue_pivot(double radians) override;  // done at once, NORMAL
  std::uint64_t queue_wheels(double left_mps, double right_mps, double seconds) override;
  void flush() override {}                               // nothing is ever running
  bool idle() const override { return true; }            // every behaviour is already done
  std::vector<BehaviorResult> take_results() override;   // finished since the last call
  void set_speed(double mps) override;                   // kept, clamped to max_speed
  double speed() const override;                         // cruise speed
  void set_ranger_threshold(Ranger, double) override {}  // nothing to trigger on
  std::array<double, kNumRangers> rangers() const override { return {}; }  // nothing in range
  std::array<bool, 2> edges() const override { return {false, false}; }    // floor everywhere
  std::array<std::int64_t, 2> encoders() const override;                   // from wheel travel
  Pose2 odometry() const override;                                         // the exact pose
  void reset_odometry(const Pose2& pose) override;                         // sets the pose
  bool place(const Pose2& pose) override;                                  // sets the pose; true
  std::string name() const override { return name_; }                      // as given

 private:
  std::uint64_t finish(BehaviorKind kind, double param, double left_m, double right_m);
  std::string name_;                  // body name
  const SimClock& clock_;             // result time stamps
  BodyConfig geometry_;               // wheel diameter, track, ticks per revolution, speeds
  mutable std::mutex mutex_;          // guards what follows
  Pose2 pose_;                        // exact pose
  double wheel_m_[2] = {0, 0};        // cumulative {left, right} wheel travel, metres
  double speed_ = 0;                  // cruise speed
  std::uint64_t next_id_ = 1;         // behaviour ids
  std::vector<BehaviorResult> done_;  // results not yet taken
};

}  // namespace garcia::cli
