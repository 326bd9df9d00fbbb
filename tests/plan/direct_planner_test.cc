#include "plan/direct_planner.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "core/rng.h"

namespace garcia::plan {
namespace {

constexpr double kPi = std::numbers::pi;

TEST(DirectPlanner, TurnsTowardTheTargetAndDrivesStraight) {
  PlanRequest r{maps::GridSpec{10, 8, 0.5}, {5, 2}, maps::Dir::kN, {2, 6}};
  Plan p = DirectPlanner().plan(r);
  ASSERT_EQ(p.steps.size(), 2u);
  EXPECT_EQ(p.steps[0].kind, BehaviorKind::kPivot);
  EXPECT_NEAR(p.steps[0].value, std::atan2(3.0, 4.0) - kPi / 2, 1e-12);  // clockwise
  EXPECT_EQ(p.steps[1].kind, BehaviorKind::kMove);
  EXPECT_NEAR(p.steps[1].value, 2.5, 1e-12);            // 5 squares of 0.5 m
  EXPECT_NEAR(p.end_yaw, std::atan2(3.0, 4.0), 1e-12);  // no return to North
}

TEST(DirectPlanner, StraightAheadNeedsNoPivot) {
  PlanRequest r{maps::GridSpec{10, 8, 0.5}, {5, 2}, maps::Dir::kW, {5, 0}};
  Plan p = DirectPlanner().plan(r);
  ASSERT_EQ(p.steps.size(), 1u);
  EXPECT_EQ(p.steps[0].kind, BehaviorKind::kMove);
  EXPECT_NEAR(p.steps[0].value, 1.0, 1e-12);
}

TEST(DirectPlanner, TakesTheShorterTurnFromAnyFacing) {
  Rng rng(7);
  for (int trial = 0; trial < 300; ++trial) {
    Cell s{static_cast<int>(rng.uniform_int(0, 9)), static_cast<int>(rng.uniform_int(0, 7))};
    Cell t{static_cast<int>(rng.uniform_int(0, 9)), static_cast<int>(rng.uniform_int(0, 7))};
    auto facing = static_cast<maps::Dir>(rng.uniform_int(0, 7));
    Plan p = DirectPlanner().plan({maps::GridSpec{10, 8, 0.5}, s, facing, t});
    // Replay in cell units.
    double yaw = 0;
    switch (facing) {
      case maps::Dir::kE:
        yaw = 0;
        break;
      case maps::Dir::kNE:
        yaw = kPi / 4;
        break;
      case maps::Dir::kN:
        yaw = kPi / 2;
        break;
      case maps::Dir::kNW:
        yaw = 3 * kPi / 4;
        break;
      case maps::Dir::kW:
        yaw = kPi;
        break;
      case maps::Dir::kSW:
        yaw = -3 * kPi / 4;
        break;
      case maps::Dir::kS:
        yaw = -kPi / 2;
        break;
      default:
        yaw = -kPi / 4;
        break;
    }
    double x = s.col, y = -s.row;
    int moves = 0;
    for (const auto& st : p.steps) {
      if (st.kind == BehaviorKind::kPivot) {
        EXPECT_LE(std::abs(st.value), kPi + 1e-12);
        EXPECT_EQ(moves, 0) << "the pivot comes first";
        yaw += st.value;
      } else {
        ++moves;
        x += st.value / 0.5 * std::cos(yaw);
        y += st.value / 0.5 * std::sin(yaw);
      }
    }
    EXPECT_LE(moves, 1);
    EXPECT_NEAR(x, t.col, 1e-9);
    EXPECT_NEAR(y, -t.row, 1e-9);
  }
}

TEST(DirectPlanner, RejectsCellsOffTheMap) {
  EXPECT_THROW(DirectPlanner().plan({maps::GridSpec{4, 4, 0.5}, {0, 0}, maps::Dir::kN, {4, 0}}),
               std::invalid_argument);
}

}  // namespace
}  // namespace garcia::plan
