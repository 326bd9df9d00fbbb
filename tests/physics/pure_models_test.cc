// Tests of the physics-free headers: grid.h, motion_profile.h, ir_model.h, odometry.h.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "maps/grid.h"
#include "physics/ir_model.h"
#include "physics/motion_profile.h"
#include "physics/odometry.h"

namespace garcia {
namespace {

TEST(GridSpec, CellCentresAndLookupFollowTheMapConvention) {
  maps::GridSpec g;  // 10 x 8 of 0.5 m
  g.origin_x = -2.0;
  g.origin_y = 2.5;
  EXPECT_DOUBLE_EQ(g.cell_center(0, 0).x, -1.75);  // row 0 is the North edge
  EXPECT_DOUBLE_EQ(g.cell_center(0, 0).y, 2.25);
  EXPECT_DOUBLE_EQ(g.cell_center(9, 7).x, 1.75);
  EXPECT_DOUBLE_EQ(g.cell_center(9, 7).y, -2.25);
  EXPECT_EQ(g.cell_of(-1.75, 2.25), (Cell{0, 0}));
  EXPECT_EQ(g.cell_of(1.99, -2.49), (Cell{9, 7}));
  EXPECT_FALSE(g.contains(g.cell_of(2.01, 0)));
  EXPECT_FALSE(g.contains(-1, 0));
  // North means row decreasing.
  const maps::Point2 c = g.cell_center(5, 3);
  const Cell north = g.cell_of(c.x + 0.5 * std::cos(maps::kYawNorth), c.y + 0.5 * std::sin(maps::kYawNorth));
  EXPECT_EQ(north, (Cell{4, 3}));
  double yaw = 0;
  ASSERT_TRUE(maps::yaw_of_direction("W", &yaw));
  EXPECT_NEAR(yaw, maps::kYawWest, 1e-12);
  ASSERT_TRUE(maps::yaw_of_direction("SE", &yaw));
  EXPECT_NEAR(yaw, -std::numbers::pi / 4, 1e-12);
  EXPECT_FALSE(maps::yaw_of_direction("X", &yaw));
}

TEST(MotionProfile, TrapezoidAndTriangle) {
  MotionProfile p(1.0, 0.2, 0.5);
  EXPECT_NEAR(p.duration(), 1.0 / 0.2 + 0.2 / 0.5, 1e-12);
  EXPECT_NEAR(p.position(p.duration()), 1.0, 1e-12);
  EXPECT_NEAR(p.speed(2.0), 0.2, 1e-12);
  EXPECT_NEAR(p.position(0.4), 0.04, 1e-12);
  MotionProfile t(0.01, 0.2, 0.5);  // too short to reach 0.2 m/s
  EXPECT_NEAR(t.duration(), 2 * std::sqrt(0.01 / 0.5), 1e-12);
  EXPECT_LT(t.speed(t.duration() / 2), 0.2);
  EXPECT_NEAR(t.position(t.duration() / 2), 0.005, 1e-12);
}

TEST(IrModel, GarciaSemantics) {
  IrModel ir;
  Rng rng(3);
  EXPECT_EQ(ir.reading(-1, rng), 0.0);    // nothing hit
  EXPECT_EQ(ir.reading(0.47, rng), 0.0);  // beyond 18 in
  EXPECT_NEAR(ir.reading(0.30, rng), 0.30, 0.01);
  // Below 4 in the reading folds back: 0.05 m looks like 0.1016^2 / 0.05 = 0.206 m.
  EXPECT_NEAR(ir.reading(0.05, rng), 0.2064, 0.01);
  EXPECT_EQ(ir.reading(0.01, rng), 0.0);  // so close it looks absent
  for (int i = 0; i < 1000; ++i) {
    const double r = ir.reading(0.2, rng);
    EXPECT_GE(r, ir.min_range);  // never below 4 in
  }
}

TEST(Odometry, StraightAndTurn) {
  Pose2 p{0, 0, 0};
  integrate_odometry(p, 1.0, 1.0, 0.2);
  EXPECT_NEAR(p.x, 1.0, 1e-12);
  const double arc = 0.1 * std::numbers::pi / 2;  // quarter turn in place
  integrate_odometry(p, -arc, arc, 0.2);
  EXPECT_NEAR(p.yaw, std::numbers::pi / 2, 1e-12);
  EXPECT_NEAR(p.x, 1.0, 1e-12);
}

}  // namespace
}  // namespace garcia
