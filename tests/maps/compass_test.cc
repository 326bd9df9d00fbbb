#include "maps/compass.h"

#include <gtest/gtest.h>

#include <numbers>

namespace garcia::maps {
namespace {

constexpr double kPi = std::numbers::pi;

TEST(Compass, NorthIsPlusHalfPi) {
  EXPECT_NEAR(maps::dir_to_yaw(maps::Dir::kN), kPi / 2, 1e-12);
  EXPECT_NEAR(maps::dir_to_yaw(maps::Dir::kE), 0, 1e-12);
  EXPECT_NEAR(maps::dir_to_yaw(maps::Dir::kW), kPi, 1e-12);
  EXPECT_NEAR(maps::dir_to_yaw(maps::Dir::kS), -kPi / 2, 1e-12);
  EXPECT_NEAR(maps::dir_to_yaw(maps::Dir::kUnknown), kPi / 2, 1e-12);
}

TEST(Compass, RoundTripAndNearest) {
  for (int k = 0; k < 8; ++k) {
    auto d = static_cast<maps::Dir>(k);
    EXPECT_EQ(maps::yaw_to_dir(maps::dir_to_yaw(d)), d);
    EXPECT_EQ(maps::yaw_to_dir(maps::dir_to_yaw(d) + 0.3), d);
    EXPECT_EQ(maps::yaw_to_dir(maps::dir_to_yaw(d) - 0.3 + 4 * kPi), d);
  }
}

TEST(Compass, WrapAngle) {
  EXPECT_NEAR(maps::wrap_angle(3 * kPi), kPi, 1e-12);
  EXPECT_NEAR(maps::wrap_angle(-kPi), kPi, 1e-12);
  EXPECT_NEAR(maps::wrap_angle(-3 * kPi / 2), kPi / 2, 1e-12);
}

}  // namespace
}  // namespace garcia::maps
