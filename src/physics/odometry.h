// Dead reckoning of a differential-drive robot from wheel travel (pure maths, no MuJoCo).
#pragma once

#include <cmath>
#include <numbers>

#include "physics/robot_hardware.h"

namespace garcia {

// Integrates one step of wheel travel (metres, left and right) into `pose` using the midpoint
// heading; `track` is the distance between the wheel contact points.
inline void integrate_odometry(Pose2& pose, double left, double right, double track) {
  const double ds = 0.5 * (left + right);
  const double dth = (right - left) / track;
  const double mid = pose.yaw + 0.5 * dth;
  pose.x += ds * std::cos(mid);
  pose.y += ds * std::sin(mid);
  pose.yaw = std::remainder(pose.yaw + dth, 2 * std::numbers::pi);
}

}  // namespace garcia
