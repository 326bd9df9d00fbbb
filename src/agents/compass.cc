#include "agents/compass.h"

#include <cmath>
#include <numbers>

namespace garcia::agents {

namespace {
constexpr double kPi = std::numbers::pi;
// The eight facings in counter-clockwise order starting at East (yaw 0).
constexpr net::Dir kCcwFromEast[8] = {net::Dir::kE, net::Dir::kNE, net::Dir::kN, net::Dir::kNW,
                                      net::Dir::kW, net::Dir::kSW, net::Dir::kS, net::Dir::kSE};
}  // namespace

double dir_to_yaw(net::Dir dir) {
  for (int k = 0; k < 8; ++k) {
    if (kCcwFromEast[k] == dir) return wrap_angle(k * kPi / 4);
  }
  return kPi / 2;  // unknown: assume North
}

net::Dir yaw_to_dir(double yaw) {
  double w = wrap_angle(yaw);
  long k = std::lround(w / (kPi / 4));  // -4..4
  k = ((k % 8) + 8) % 8;
  return kCcwFromEast[k];
}

double wrap_angle(double radians) {
  double w = std::remainder(radians, 2 * kPi);  // [-pi, pi]
  if (w <= -kPi) w += 2 * kPi;
  return w;
}

}  // namespace garcia::agents
