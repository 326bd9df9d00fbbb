#include "physics/garcia_body.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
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
  auto w = make_world("thesis-10x8", {at(0, -1.5, maps::kYawNorth)});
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
    auto w = make_world("thesis-10x8", {at(0, 0, maps::kYawNorth)});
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

namespace garcia {
namespace {

using testing::angle_diff;
using testing::at;
using testing::make_world;
using testing::run_until_idle;

class GarciaHardwareTest : public testing::PhysicsTest {};

// The encoders against the wheels' true hinge angles (mjData qpos), not against the
// encoder's own tick formula: after every control tick of a one-revolution move and a pivot,
// each wheel's tick count since the start equals its true turned angle times 3648 / 2 pi
// to within one tick of quantization, and the move turns each wheel once to within three ticks
// (the move ends within done_tolerance, ~1.2 ticks, of its goal, plus one tick of quantization
// and the stop).
TEST_F(GarciaHardwareTest, EncoderTicksFollowTheTrueWheelAngle) {
  auto w = make_world("thesis-10x8", {at(0, -1.5, maps::kYawNorth)});
  w->run_for(0.2);
  const RobotIds& ids = w->scene().robots[0];
  const mjData* d = w->data();
  const auto e0 = w->body(0).encoders();
  const double q0[2] = {d->qpos[ids.wheel_qpos[0]], d->qpos[ids.wheel_qpos[1]]};
  const double per_rad = 3648 / (2 * std::numbers::pi);
  double worst = 0;
  int ticks = 0;
  auto check_tick = [&] {
    const auto e = w->body(0).encoders();
    for (int s = 0; s < 2; ++s) {
      const double true_ticks = (d->qpos[ids.wheel_qpos[s]] - q0[s]) * per_rad;
      const double off = std::abs(static_cast<double>(e[s] - e0[s]) - true_ticks);
      worst = std::max(worst, off);
      ASSERT_LE(off, 1.0 + 1e-9) << "wheel " << s << " at tick " << ticks;
    }
    ++ticks;
  };
  w->body(0).queue_move(std::numbers::pi * 0.1016);  // one revolution of a 4 in wheel
  while (ticks < 5000 && (ticks < 2 || !w->body(0).idle())) {
    w->tick();
    check_tick();
  }
  for (int s = 0; s < 2; ++s) {
    const double turns = (d->qpos[ids.wheel_qpos[s]] - q0[s]) / (2 * std::numbers::pi);
    std::printf("wheel %d: true turns %.6f, ticks %lld\n", s, turns,
                static_cast<long long>(w->body(0).encoders()[s] - e0[s]));
    EXPECT_NEAR(turns * 3648, 3648, 3) << "wheel " << s;
  }
  // A pivot turns the wheels opposite ways; the ticks still follow each wheel's angle.
  w->body(0).queue_pivot(std::numbers::pi / 2);
  const int before = ticks;
  while (ticks < before + 5000 && (ticks < before + 2 || !w->body(0).idle())) {
    w->tick();
    check_tick();
  }
  const double dl = d->qpos[ids.wheel_qpos[0]] - q0[0], dr = d->qpos[ids.wheel_qpos[1]] - q0[1];
  EXPECT_GT(std::abs(dl - dr), 1.0) << "the pivot did not turn the wheels against each other";
  std::printf("worst tick-vs-angle offset %.3f ticks over %d ticks\n", worst, ticks);
  EXPECT_GT(ticks, 50);
}

TEST_F(GarciaHardwareTest, OdometryAfterTwoMetreSquareIsWithinFiveCentimetres) {
  auto w = make_world("thesis-10x8", {at(-1.0, -1.75, maps::kYawNorth)});
  w->run_for(0.2);
  GarciaBody& b = w->body(0);
  b.reset_odometry(w->true_pose(0));
  for (int side = 0; side < 4; ++side) {
    b.queue_move(2.0);
    b.queue_pivot(-std::numbers::pi / 2);
  }
  run_until_idle(*w, 0, 120);
  for (const auto& r : b.take_results()) EXPECT_EQ(r.status, BehaviorStatus::kNormal);
  const Pose2 truth = w->true_pose(0), odo = b.odometry();
  const double err = std::hypot(truth.x - odo.x, truth.y - odo.y);
  RecordProperty("odometry_error_m", std::to_string(err));
  std::printf(
      "2 m square: odometry error %.4f m, heading error %.3f deg, truth back at start "
      "within %.4f m\n",
      err, testing::deg(angle_diff(truth.yaw, odo.yaw)), std::hypot(truth.x + 1.0, truth.y + 1.75));
  EXPECT_LT(err, 0.05);
}

// Puts the robot so that its front-left ranger (yaw +30 deg) faces North, its face `gap`
// metres south of the thesis arena's north wall (inner face at y = 2.5).
Pose2 facing_north_wall(double gap) {
  const double yaw = maps::kYawNorth - std::numbers::pi / 6;
  const double sx = 0.105, sy = 0.045;  // front-left site in the axle frame
  const double y = 2.5 - gap - (std::sin(yaw) * sx + std::cos(yaw) * sy);
  const double x = 0.3 - (std::cos(yaw) * sx - std::sin(yaw) * sy);
  return Pose2{x, y, yaw};
}

TEST_F(GarciaHardwareTest, FrontRangerReadsDistanceFromItsFace) {
  for (double gap : {0.30, 0.60}) {
    const Pose2 p = facing_north_wall(gap);
    auto w = make_world("thesis-10x8", {at(p.x, p.y, p.yaw)});
    w->run_for(0.2);
    const double r = w->body(0).rangers()[static_cast<int>(Ranger::kFrontLeft)];
    std::printf("front-left ranger %.2f m from the wall reads %.4f m\n", gap, r);
    if (gap < 0.5) {
      EXPECT_NEAR(r, 0.30, 0.01);
    } else {
      EXPECT_EQ(r, 0.0);  // beyond 18 in: nothing in range
    }
  }
}

TEST_F(GarciaHardwareTest, RangerThresholdEndsMoveWithItsStatus) {
  const Pose2 p = facing_north_wall(0.40);
  auto w = make_world("thesis-10x8", {at(p.x, p.y, p.yaw)});
  GarciaBody& b = w->body(0);
  b.set_ranger_threshold(Ranger::kFrontLeft, 0.25);
  b.queue_move(0.5);
  b.queue_move(0.5);
  run_until_idle(*w, 0);
  auto res = b.take_results();
  ASSERT_EQ(res.size(), 2u);
  EXPECT_EQ(res[0].status, BehaviorStatus::kFrontLeft);
  EXPECT_EQ(res[1].status, BehaviorStatus::kWontExecute);
  EXPECT_TRUE(w->collisions().empty()) << "stopped before touching the wall";
}

TEST_F(GarciaHardwareTest, MoveTowardTableEdgeEndsWithFallAndRobotStaysOnTable) {
  // Tabletop: 2 m x 2 m, top at 0.75 m, east edge at x = 1.0. Start in cell (1, 3) facing East.
  auto w = make_world("tabletop", {[] {
                        RobotPlacement r;
                        r.cell = {1, 3};
                        r.yaw = maps::kYawEast;
                        return r;
                      }()});
  w->run_for(0.2);
  const double z0 = w->true_z(0);
  w->body(0).queue_move(1.0);
  w->body(0).queue_pivot(1.0);
  run_until_idle(*w, 0);
  w->run_for(1.0);
  auto res = w->body(0).take_results();
  ASSERT_EQ(res.size(), 2u);
  EXPECT_TRUE(res[0].status == BehaviorStatus::kFallLeft ||
              res[0].status == BehaviorStatus::kFallRight)
      << to_string(res[0].status);
  EXPECT_EQ(res[1].status, BehaviorStatus::kWontExecute);
  const Pose2 p = w->true_pose(0);
  std::printf("fall: stopped with the axle at x = %.4f (edge at 1.0), z drop %.5f m\n", p.x,
              z0 - w->true_z(0));
  EXPECT_LT(p.x, 1.0);
  EXPECT_NEAR(w->true_z(0), z0, 0.005);
  EXPECT_TRUE(w->falls().empty());
  EXPECT_TRUE(w->body(0).edges()[0] || w->body(0).edges()[1]);
}

TEST_F(GarciaHardwareTest, AfterAFallStopABackwardMoveBacksOffTheEdge) {
  auto w = make_world("tabletop", {[] {
                        RobotPlacement r;
                        r.cell = {1, 3};
                        r.yaw = maps::kYawEast;
                        return r;
                      }()});
  w->run_for(0.2);
  const double z0 = w->true_z(0);
  w->body(0).queue_move(1.0);
  run_until_idle(*w, 0);
  const double stopped_x = w->true_pose(0).x;
  ASSERT_TRUE(w->body(0).edges()[0] || w->body(0).edges()[1]);
  w->body(0).queue_move(-0.1);  // a forward move or a pivot would end FALL at once
  run_until_idle(*w, 0);
  auto res = w->body(0).take_results();
  ASSERT_EQ(res.size(), 2u);
  EXPECT_EQ(res[1].status, BehaviorStatus::kNormal) << to_string(res[1].status);
  EXPECT_NEAR(w->true_pose(0).x, stopped_x - 0.1, 0.01);
  EXPECT_FALSE(w->body(0).edges()[0] || w->body(0).edges()[1]);
  EXPECT_NEAR(w->true_z(0), z0, 0.005);
  EXPECT_TRUE(w->falls().empty());
}

TEST_F(GarciaHardwareTest, FlushAbortsTheRunningMoveAndDropsTheQueue) {
  auto w = make_world("thesis-10x8", {at(0, -1.5, maps::kYawNorth)});
  GarciaBody& b = w->body(0);
  const auto first = b.queue_move(1.0);
  const auto second = b.queue_move(1.0);
  const auto third = b.queue_pivot(1.0);
  EXPECT_FALSE(b.idle());
  w->run_for(1.0);
  b.flush();
  w->tick();
  EXPECT_TRUE(b.idle());
  auto res = b.take_results();
  ASSERT_EQ(res.size(), 3u);
  EXPECT_EQ(res[0].id, first);
  EXPECT_EQ(res[0].status, BehaviorStatus::kAbort);
  EXPECT_GE(res[0].started, 0);
  EXPECT_EQ(res[1].id, second);
  EXPECT_EQ(res[1].status, BehaviorStatus::kWontExecute);
  EXPECT_EQ(res[1].started, -1);
  EXPECT_EQ(res[2].id, third);
  EXPECT_EQ(res[2].status, BehaviorStatus::kWontExecute);
  const Pose2 at_flush = w->true_pose(0);
  w->run_for(1.0);
  EXPECT_LT(std::hypot(w->true_pose(0).x - at_flush.x, w->true_pose(0).y - at_flush.y), 0.03)
      << "brakes after the flush";
  // A behaviour queued after a flush runs normally.
  b.queue_move(0.1);
  run_until_idle(*w, 0);
  res = b.take_results();
  ASSERT_EQ(res.size(), 1u);
  EXPECT_EQ(res[0].status, BehaviorStatus::kNormal);
}

TEST_F(GarciaHardwareTest, PushingAWallStalls) {
  auto w = make_world("thesis-10x8", {at(0, 2.2, maps::kYawNorth)});
  w->body(0).queue_move(1.0);
  w->body(0).queue_move(1.0);
  run_until_idle(*w, 0, 20);
  auto res = w->body(0).take_results();
  ASSERT_EQ(res.size(), 2u);
  EXPECT_EQ(res[0].status, BehaviorStatus::kStall);
  EXPECT_EQ(res[1].status, BehaviorStatus::kWontExecute);
  ASSERT_FALSE(w->collisions().empty());
  EXPECT_EQ(w->collisions()[0].other, "wall_north");
}

TEST_F(GarciaHardwareTest, WheelsRunsForItsDuration) {
  auto w = make_world("thesis-10x8", {at(0, -1.5, maps::kYawNorth)});
  w->body(0).queue_wheels(0.1, 0.1, 2.0);
  run_until_idle(*w, 0);
  auto res = w->body(0).take_results();
  ASSERT_EQ(res.size(), 1u);
  EXPECT_EQ(res[0].status, BehaviorStatus::kNormal);
  EXPECT_NEAR(to_seconds(res[0].ended - res[0].started), 2.0, 0.011);
  w->run_for(0.5);
  // 0.1 m/s for 2 s with a 0.5 m/s^2 ramp up (0.01 m short) and a braking ramp (+0.0025 m).
  EXPECT_NEAR(w->true_pose(0).y + 1.5, 0.1925, 0.01);
}

TEST_F(GarciaHardwareTest, BadCommandsThrow) {
  auto w = make_world("thesis-10x8", {at(0, 0, maps::kYawNorth)});
  GarciaBody& b = w->body(0);
  EXPECT_THROW(b.queue_move(std::nan("")), std::invalid_argument);
  EXPECT_THROW(b.queue_wheels(0.1, 0.1, 0), std::invalid_argument);
  EXPECT_THROW(b.set_speed(-1), std::invalid_argument);
  EXPECT_THROW(b.set_ranger_threshold(Ranger::kRearLeft, -0.1), std::invalid_argument);
  b.set_speed(5.0);
  EXPECT_DOUBLE_EQ(b.speed(), 0.40);  // clamped to the maximum
}

TEST_F(GarciaHardwareTest, PlaceMovesTheBodyAndResetsOdometry) {
  auto w = make_world("thesis-10x8", {at(0, 0, maps::kYawNorth)});
  EXPECT_TRUE(w->body(0).place(Pose2{1.25, -0.75, maps::kYawEast}));
  w->run_for(0.2);
  const Pose2 p = w->true_pose(0);
  EXPECT_NEAR(p.x, 1.25, 1e-3);
  EXPECT_NEAR(p.y, -0.75, 1e-3);
  EXPECT_NEAR(angle_diff(p.yaw, maps::kYawEast), 0, 1e-3);
  EXPECT_NEAR(w->body(0).odometry().x, 1.25, 1e-3);
}

// Blocked wheels (an episode's stall event): the jam holds the body, the body's own stall
// detection ends the move STALL, and once the wheels are free a move runs normally.
void expect_block_holds(World& w) {
  GarciaBody& b = w.body(0);
  w.run_for(0.3);  // settle on the floor
  b.set_wheels_blocked(true);
  EXPECT_TRUE(b.wheels_blocked());
  const Pose2 p0 = w.true_pose(0);
  b.queue_move(1.0);
  b.queue_move(0.5);
  run_until_idle(w, 0, 10);
  w.run_for(1.0);  // still blocked: nothing creeps
  const Pose2 p1 = w.true_pose(0);
  const double moved = std::hypot(p1.x - p0.x, p1.y - p0.y);
  std::printf("blocked move 1.0: moved %.5f m, heading change %.4f deg\n", moved,
              testing::deg(angle_diff(p1.yaw, p0.yaw)));
  EXPECT_LT(moved, 0.01);
  auto res = b.take_results();
  ASSERT_EQ(res.size(), 2u);
  EXPECT_EQ(res[0].status, BehaviorStatus::kStall);
  EXPECT_EQ(res[1].status, BehaviorStatus::kWontExecute);
  // A stall is reported within the time the profile needs to lead by stall_error (~0.35 s).
  EXPECT_LT(to_seconds(res[0].ended - res[0].started), 0.6);
  b.queue_pivot(std::numbers::pi / 2);
  run_until_idle(w, 0, 10);
  res = b.take_results();
  ASSERT_EQ(res.size(), 1u);
  EXPECT_EQ(res[0].status, BehaviorStatus::kStall);
  EXPECT_LT(std::abs(testing::deg(angle_diff(w.true_pose(0).yaw, p0.yaw))), 1.0);

  b.set_wheels_blocked(false);
  const Pose2 p2 = w.true_pose(0);
  b.queue_move(1.0);
  run_until_idle(w, 0);
  res = b.take_results();
  ASSERT_EQ(res.size(), 1u);
  EXPECT_EQ(res[0].status, BehaviorStatus::kNormal);
  const Pose2 p3 = w.true_pose(0);
  EXPECT_NEAR(std::hypot(p3.x - p2.x, p3.y - p2.y), 1.0, 0.01);
}

TEST_F(GarciaHardwareTest, BlockedWheelsStallAMoveAndHoldTheBodyUntilFreed) {
  auto w = make_world("thesis-10x8", {at(0, -1.5, maps::kYawNorth)});
  expect_block_holds(*w);
}

TEST_F(GarciaHardwareTest, BlockedWheelsHoldWithMujocoActuatorsToo) {
  SceneSpec spec;
  spec.arena = "thesis-10x8";
  spec.models_dir = GARCIA_MODELS_DIR;
  spec.robots = {at(0, -1.5, maps::kYawNorth)};
  spec.wheels = WheelDrive::kMujocoActuators;
  World w(build_scene(spec));
  expect_block_holds(w);
}

// Blocked while driving at cruise speed: the jam stops the wheels at once, the body skids to a
// stop within a few centimetres and the move ends STALL.
TEST_F(GarciaHardwareTest, WheelsBlockedMidMoveStopTheBody) {
  auto w = make_world("thesis-10x8", {at(0, -1.5, maps::kYawNorth)});
  GarciaBody& b = w->body(0);
  w->run_for(0.3);
  b.queue_move(2.0);
  w->run_for(2.0);  // at cruise speed (0.2 m/s) by now
  const Pose2 p0 = w->true_pose(0);
  b.set_wheels_blocked(true);
  run_until_idle(*w, 0, 10);
  w->run_for(1.0);
  const Pose2 p1 = w->true_pose(0);
  const double slid = std::hypot(p1.x - p0.x, p1.y - p0.y);
  std::printf("blocked at 0.2 m/s: slid %.4f m\n", slid);
  EXPECT_LT(slid, 0.05);
  auto res = b.take_results();
  ASSERT_EQ(res.size(), 1u);
  EXPECT_EQ(res[0].status, BehaviorStatus::kStall);
}

}  // namespace
}  // namespace garcia
