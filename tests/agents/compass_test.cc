#include "agents/compass.h"

#include <gtest/gtest.h>

#include <numbers>

namespace garcia::agents {
namespace {

constexpr double kPi = std::numbers::pi;

TEST(Compass, NorthIsPlusHalfPi) {
  EXPECT_NEAR(dir_to_yaw(net::Dir::kN), kPi / 2, 1e-12);
  EXPECT_NEAR(dir_to_yaw(net::Dir::kE), 0, 1e-12);
  EXPECT_NEAR(dir_to_yaw(net::Dir::kW), kPi, 1e-12);
  EXPECT_NEAR(dir_to_yaw(net::Dir::kS), -kPi / 2, 1e-12);
  EXPECT_NEAR(dir_to_yaw(net::Dir::kUnknown), kPi / 2, 1e-12);
}

TEST(Compass, RoundTripAndNearest) {
  for (int k = 0; k < 8; ++k) {
    auto d = static_cast<net::Dir>(k);
    EXPECT_EQ(yaw_to_dir(dir_to_yaw(d)), d);
    EXPECT_EQ(yaw_to_dir(dir_to_yaw(d) + 0.3), d);
    EXPECT_EQ(yaw_to_dir(dir_to_yaw(d) - 0.3 + 4 * kPi), d);
  }
}

TEST(Compass, WrapAngle) {
  EXPECT_NEAR(wrap_angle(3 * kPi), kPi, 1e-12);
  EXPECT_NEAR(wrap_angle(-kPi), kPi, 1e-12);
  EXPECT_NEAR(wrap_angle(-3 * kPi / 2), kPi / 2, 1e-12);
}

}  // namespace
}  // namespace garcia::agents
