#include "maps/compass.h"

#include <cmath>
#include <numbers>
#include <string>

namespace garcia::maps {

namespace {
constexpr double kPi = std::numbers::pi;
// The eight facings in counter-clockwise order starting at East (yaw 0).
constexpr Dir kCcwFromEast[8] = {Dir::kE, Dir::kNE, Dir::kN, Dir::kNW,
                                      Dir::kW, Dir::kSW, Dir::kS, Dir::kSE};
}  // namespace

double dir_to_yaw(Dir dir) {
  for (int k = 0; k < 8; ++k) {
    if (kCcwFromEast[k] == dir) return wrap_angle(k * kPi / 4);
  }
  return kPi / 2;  // unknown: assume North
}

Dir yaw_to_dir(double yaw) {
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

bool yaw_of_direction(const std::string& dir, double* yaw) {
  static constexpr double q = kPi / 4;
  const char* names[] = {"E", "NE", "N", "NW", "W", "SW", "S", "SE"};
  for (int i = 0; i < 8; ++i) {
    if (dir == names[i]) {
      *yaw = std::remainder(i * q, 2 * kPi);
      return true;
    }
  }
  return false;
}

}  // namespace garcia::maps
