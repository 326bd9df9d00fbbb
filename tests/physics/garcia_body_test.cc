#include "physics/garcia_body.h"

#include <cmath>
#include <numbers>

#include "physics_test_support.h"

namespace garcia {
namespace {

using testing::angle_diff;
using testing::at;
using testing::deg;
using testing::make_world;
using testing::run_until_idle;

class GarciaBodyTest : public testing::PhysicsTest {};

TEST_F(GarciaBodyTest, MoveOneMetreOnTheThesisFloor) {
  auto w = make_world("thesis-10x8", {at(0, -1.5, kYawNorth)});
  w->run_for(0.3);  // settle on the floor
  const Pose2 p0 = w->true_pose(0);
  const auto id = w->body(0).queue_move(1.0);
  run_until_idle(*w, 0);
  const Pose2 p1 = w->true_pose(0);
  const double travel = std::hypot(p1.x - p0.x, p1.y - p0.y);
  RecordProperty("travel_m", std::to_string(travel));
  EXPECT_NEAR(travel, 1.0, 0.01);
  EXPECT_LT(std::abs(deg(angle_diff(p1.yaw, p0.yaw))), 1.0);
  auto results = w->body(0).take_results();
  ASSERT_EQ(results.size(), 1u);
  EXPECT_EQ(results[0].id, id);
  EXPECT_EQ(results[0].status, BehaviorStatus::kNormal);
  std::printf("move 1.0: travel %.5f m, heading change %.4f deg, took %.2f s\n", travel,
              deg(angle_diff(p1.yaw, p0.yaw)), to_seconds(results[0].ended - results[0].started));
}

TEST_F(GarciaBodyTest, PivotQuarterTurnsBothWays) {
  for (double angle : {std::numbers::pi / 2, -std::numbers::pi / 2}) {
    auto w = make_world("thesis-10x8", {at(0, 0, kYawNorth)});
    w->run_for(0.3);
    const Pose2 p0 = w->true_pose(0);
    w->body(0).queue_pivot(angle);
    run_until_idle(*w, 0);
    const Pose2 p1 = w->true_pose(0);
    const double turned = angle_diff(p1.yaw, p0.yaw);
    std::printf("pivot %+.4f: turned %+.4f rad (error %.3f deg), drift %.4f m\n", angle, turned,
                deg(turned - angle), std::hypot(p1.x - p0.x, p1.y - p0.y));
    EXPECT_LT(std::abs(deg(turned - angle)), 1.0);
    auto results = w->body(0).take_results();
    ASSERT_EQ(results.size(), 1u);
    EXPECT_EQ(results[0].status, BehaviorStatus::kNormal);
  }
}

}  // namespace
}  // namespace garcia
