#include "physics/world.h"

#include <poll.h>

#include <atomic>
#include <cstring>
#include <numbers>
#include <thread>

#include "cli/demo_drive.h"
#include "core/lockstep_gate.h"
#include "physics/placements.h"
#include "physics_test_support.h"
#include "../test_watchdog.h"

namespace garcia {
namespace {

using namespace std::chrono_literals;
using testing::at;
using testing::make_world;

class WorldTest : public testing::PhysicsTest {};

// Four robots driving squares with noisy rangers and a ranger trigger; returns the final state.
std::vector<double> run_scenario(std::uint64_t seed) {
  WorldConfig cfg;
  cfg.seed = seed;
  SceneSpec spec;
  spec.arena = "obstacles";
  spec.models_dir = GARCIA_MODELS_DIR;
  spec.robots = spread_placements(build_scene(spec).grid, 4);
  World w(build_scene(spec), cfg);
  std::vector<cli::SquarePatrol> patrols(4, cli::SquarePatrol(0.75));
  for (int i = 0; i < 4; ++i) w.body(i).set_ranger_threshold(Ranger::kFrontLeft, 0.2);
  for (int t = 0; t < 1500; ++t) {
    for (int i = 0; i < 4; ++i) patrols[static_cast<size_t>(i)].update(w.body(i));
    w.tick();
  }
  const mjData* d = w.data();
  std::vector<double> state(d->qpos, d->qpos + w.model()->nq);
  state.insert(state.end(), d->qvel, d->qvel + w.model()->nv);
  for (int i = 0; i < 4; ++i) {
    for (double r : w.body(i).rangers()) state.push_back(r);
    const Pose2 o = w.body(i).odometry();
    state.insert(state.end(), {o.x, o.y, o.yaw});
  }
  return state;
}

TEST_F(WorldTest, SameScenarioAndSeedGiveBitIdenticalState) {
  const auto a = run_scenario(7), b = run_scenario(7), c = run_scenario(8);
  ASSERT_EQ(a.size(), b.size());
  EXPECT_EQ(std::memcmp(a.data(), b.data(), a.size() * sizeof(double)), 0);
  EXPECT_NE(std::memcmp(a.data(), c.data(), a.size() * sizeof(double)), 0)
      << "another seed changes the ranger noise";
}

TEST_F(WorldTest, RobotsDrivenIntoEachOtherRecordOneCollision) {
  auto w = make_world("thesis-10x8", {at(-0.6, 0, maps::kYawEast), at(0.6, 0, maps::kYawWest)});
  w->body(0).queue_move(1.0);
  w->body(1).queue_move(1.0);
  w->run_until([&] { return w->body(0).idle() && w->body(1).idle(); }, 20);
  ASSERT_EQ(w->collisions().size(), 1u);
  const CollisionEvent& c = w->collisions()[0];
  EXPECT_EQ(c.robot, 0);
  EXPECT_EQ(c.other_robot, 1);
  EXPECT_EQ(c.other, "r1");
  EXPECT_GT(c.time, 0);
  // The chassis fronts (0.107 m ahead of each axle) meet after ~0.49 m each, at ~2.7 s.
  EXPECT_NEAR(to_seconds(c.time), 2.7, 0.1);
  EXPECT_NEAR(w->true_pose(1).x - w->true_pose(0).x, 0.214, 0.01) << "still touching";
  for (int i = 0; i < 2; ++i) {
    auto res = w->body(i).take_results();
    ASSERT_EQ(res.size(), 1u);
    EXPECT_EQ(res[0].status, BehaviorStatus::kStall) << "robot " << i;
  }
  w->run_for(1.0);
  EXPECT_EQ(w->collisions().size(), 1u) << "one contact episode, one collision";
}

TEST_F(WorldTest, RobotPutPastTheTableEdgeFallsAndTheFallIsRecorded) {
  RobotPlacement p;
  p.cell = {1, 3};
  auto w = make_world("tabletop", {p});
  w->run_for(0.5);
  EXPECT_TRUE(w->falls().empty());
  w->body(0).place(Pose2{1.3, 0.25, maps::kYawNorth});  // in the air beyond the east edge
  w->run_for(1.5);
  ASSERT_EQ(w->falls().size(), 1u);
  EXPECT_EQ(w->falls()[0].robot_name, "r0");
  EXPECT_LT(w->true_z(0), 0.2);  // on the floor, 0.75 m below the table top
}

TEST_F(WorldTest, TrajectoryAndPathLengthFollowTheRobot) {
  WorldConfig cfg;
  cfg.trajectory_period = 0.5;
  auto w = make_world("thesis-10x8", {at(0, -1, maps::kYawNorth)}, cfg);
  w->body(0).queue_move(1.0);
  w->run_for(7.0);
  EXPECT_NEAR(w->path_length(0), 1.0, 0.01);
  const auto& tr = w->trajectory();
  ASSERT_EQ(tr.size(), 15u);  // t = 0, 0.5, ..., 7.0
  EXPECT_EQ(tr.front().time, 0);
  EXPECT_EQ(tr.back().time, from_seconds(7.0));
  EXPECT_NEAR(tr.back().truth.y, 0.0, 0.01);
  EXPECT_NEAR(tr.back().odometry.y, tr.back().truth.y, 0.01);
}

TEST_F(WorldTest, ControlPeriodMustBeAMultipleOfTheTimestep) {
  WorldConfig cfg;
  cfg.control_period = 0.0123;
  EXPECT_THROW(make_world("thesis-10x8", {}, cfg), std::invalid_argument);
}

// Plain threads act as agents: each joins the gate, drives its robot through RobotHardware
// (a move, then a pivot), and parks after handling each tick. The World may advance only when
// every agent is parked, so each agent sees each result at the tick it ended.
TEST_F(WorldTest, AgentThreadsDriveBodiesInLockstep) {
  LockstepGate gate({ClockMode::kLockstep, 1.0, kTestWatchdog});
  auto w = make_world("thesis-10x8", {at(-1, 0, maps::kYawNorth), at(1, 0, maps::kYawNorth)}, {}, &gate);
  constexpr int kAgents = 2;
  std::atomic<int> finished{0};
  std::vector<std::vector<std::pair<BehaviorResult, SimNanos>>> seen(kAgents);
  std::vector<LockstepGate::ParticipantId> ids;
  for (int a = 0; a < kAgents; ++a) ids.push_back(gate.join("agent " + std::to_string(a)));
  std::vector<std::thread> agents;
  for (int a = 0; a < kAgents; ++a) {
    agents.emplace_back([&, a] {
      RobotHardware& hw = w->hardware(a);
      const auto id = ids[static_cast<size_t>(a)];
      hw.queue_move(0.3 + 0.1 * a);
      int step = 0;
      gate.park(id);
      while (true) {
        pollfd p{gate.tick_fd(id), POLLIN, 0};
        if (::poll(&p, 1, 5000) != 1 || gate.is_shut_down()) break;
        gate.consume_tick(id);
        for (const auto& r : hw.take_results()) {
          seen[static_cast<size_t>(a)].emplace_back(r, w->clock().now());
          if (++step == 1) hw.queue_pivot(std::numbers::pi / 2);
        }
        if (step == 2) {
          ++finished;
          gate.leave(id);
          return;
        }
        gate.park(id);
      }
    });
  }
  w->run_until([&] { return finished.load() == kAgents; }, 30);
  gate.shutdown();
  for (auto& t : agents) t.join();
  EXPECT_EQ(gate.stats().watchdog_fires, 0u);
  for (int a = 0; a < kAgents; ++a) {
    const auto& s = seen[static_cast<size_t>(a)];
    ASSERT_EQ(s.size(), 2u) << "agent " << a;
    EXPECT_EQ(s[0].first.kind, BehaviorKind::kMove);
    EXPECT_EQ(s[0].first.status, BehaviorStatus::kNormal);
    EXPECT_EQ(s[1].first.kind, BehaviorKind::kPivot);
    EXPECT_EQ(s[1].first.status, BehaviorStatus::kNormal);
    for (const auto& [r, when] : s) EXPECT_EQ(when, r.ended) << "seen at the tick it ended";
    // The pivot was queued on the tick the move ended, so it started on the next tick.
    EXPECT_EQ(s[1].first.started, s[0].first.ended);
  }
  EXPECT_NEAR(w->true_pose(1).y - w->true_pose(0).y, 0.1, 0.005);
}

}  // namespace
}  // namespace garcia
