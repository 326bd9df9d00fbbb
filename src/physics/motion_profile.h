// Trapezoidal motion profile (pure maths, no MuJoCo): position and speed along a path of
// length `distance` >= 0 with cruise speed `speed` and acceleration `accel` from rest to rest.
// Triangular when the distance is too short to reach the cruise speed.
#pragma once

#include <algorithm>
#include <cmath>

namespace garcia {

class MotionProfile {
 public:
  MotionProfile() = default;
  MotionProfile(double distance, double speed, double accel)  // all >= 0; speed, accel > 0
      : d_(distance), a_(accel) {
    v_ = std::min(speed, std::sqrt(d_ * a_));  // peak speed actually reached
    t_acc_ = v_ / a_;
    const double d_acc = 0.5 * a_ * t_acc_ * t_acc_;
    t_cruise_ = v_ > 0 ? (d_ - 2 * d_acc) / v_ : 0;
    if (t_cruise_ < 0) t_cruise_ = 0;
  }
  double duration() const { return 2 * t_acc_ + t_cruise_; }  // seconds from start to rest
  double distance() const { return d_; }                      // total path length
  double position(double t) const {                           // distance covered after t seconds
    if (t <= 0) return 0;
    if (t >= duration()) return d_;
    if (t < t_acc_) return 0.5 * a_ * t * t;
    const double d_acc = 0.5 * a_ * t_acc_ * t_acc_;
    if (t < t_acc_ + t_cruise_) return d_acc + v_ * (t - t_acc_);
    const double td = duration() - t;
    return d_ - 0.5 * a_ * td * td;
  }
  double speed(double t) const {  // speed at t seconds
    if (t <= 0 || t >= duration()) return 0;
    if (t < t_acc_) return a_ * t;
    if (t < t_acc_ + t_cruise_) return v_;
    return a_ * (duration() - t);
  }

 private:
  double d_ = 0;         // total distance
  double a_ = 1;         // acceleration
  double v_ = 0;         // peak speed
  double t_acc_ = 0;     // time to accelerate to v_
  double t_cruise_ = 0;  // time at v_
};

}  // namespace garcia
