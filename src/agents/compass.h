// Facings of the grid protocol (net::Dir) as yaw angles, and back. World frame as in
// physics/robot_hardware.h: yaw counter-clockwise from East, so North (row decreasing) = +pi/2.
#pragma once

#include "net/message.h"

namespace garcia::agents {

// Yaw in radians of a facing; kUnknown is taken as North, as the thesis's robots assume.
double dir_to_yaw(net::Dir dir);
// The compass facing (of the eight) nearest to a yaw in radians.
net::Dir yaw_to_dir(double yaw);
// Angle wrapped into (-pi, pi].
double wrap_angle(double radians);

}  // namespace garcia::agents
