// Motion and sensor reactions of AgentCore (src/agents/agent_motion.cc) on real physics: a
// MuJoCo World stepped by the test thread, AgentCores ticked after every World tick, their
// messages handed to each other in memory at the next tick (no sockets). A breadth-first test
// planner that reads the map stands in for the map-aware planners.
#include <gtest/gtest.h>

#include <cmath>
#include <deque>
#include <filesystem>
#include <fstream>
#include <functional>
#include <memory>
#include <numbers>
#include <queue>
#include <string>
#include <vector>

#include "agents/agent_core.h"
#include "maps/compass.h"
#include "physics/scene_builder.h"
#include "physics/world.h"

namespace garcia::agents {
namespace {

constexpr const char* kHost = "127.0.0.2";

// Shortest 4-connected path on the map (cells and moves blocked, cells to avoid), one pivot
// and one move of a cell per step, starting from the real heading.
class BfsPlanner : public plan::Planner {
 public:
  std::string name() const override { return "test-bfs"; }
  bool uses_map() const override { return true; }
  plan::Plan plan(const plan::PlanRequest& q) const override {
    plan::validate_request(q);
    const int rows = q.grid.rows, cols = q.grid.cols;
    auto id = [&](net::Cell c) { return c.row * cols + c.col; };
    auto free = [&](net::Cell c) {
      if (c.row < 0 || c.row >= rows || c.col < 0 || c.col >= cols) return false;
      if (q.occupancy && q.occupancy->blocked(c)) return false;
      for (const net::Cell& a : q.avoid) {
        if (a == c) return false;
      }
      return true;
    };
    std::vector<int> from(static_cast<size_t>(rows * cols), -2);
    std::queue<net::Cell> open;
    open.push(q.start);
    from[static_cast<size_t>(id(q.start))] = -1;
    while (!open.empty()) {
      const net::Cell c = open.front();
      open.pop();
      for (int k = 0; k < maps::kCompassMoves; k += 2) {
        const net::Cell n{c.row + maps::kMoveDRow[static_cast<size_t>(k)],
                          c.col + maps::kMoveDCol[static_cast<size_t>(k)]};
        if (!free(n) || from[static_cast<size_t>(id(n))] != -2) continue;
        if (q.occupancy && q.occupancy->move_blocked(c, k)) continue;
        from[static_cast<size_t>(id(n))] = id(c);
        open.push(n);
      }
    }
    plan::Plan p;
    if (from[static_cast<size_t>(id(q.target))] == -2) {
      p.reachable = false;
      p.why = "no path";
      return p;
    }
    std::deque<net::Cell> cells;
    for (int at = id(q.target); at != -1; at = from[static_cast<size_t>(at)]) {
      cells.push_front({at / cols, at % cols});
    }
    double yaw = q.start_yaw ? *q.start_yaw : maps::dir_to_yaw(q.facing);
    for (size_t i = 1; i < cells.size(); ++i) {
      const double want =
          std::atan2(-(cells[i].row - cells[i - 1].row), cells[i].col - cells[i - 1].col);
      const double turn = maps::wrap_angle(want - yaw);
      if (std::abs(turn) > 1e-3) p.steps.push_back({BehaviorKind::kPivot, turn});
      p.steps.push_back({BehaviorKind::kMove, q.grid.square});
      yaw = want;
    }
    p.cells.assign(cells.begin(), cells.end());
    p.end_yaw = yaw;
    return p;
  }
};

// A team planner: every member alone by BfsPlanner, each one after the first waiting 2 s per
// place in address order before it starts. Keeps every request it was given.
class StaggeredTeamPlanner : public BfsPlanner {
 public:
  explicit StaggeredTeamPlanner(std::shared_ptr<std::vector<plan::TeamPlanRequest>> seen)
      : seen_(std::move(seen)) {}
  bool plans_team() const override { return true; }
  std::vector<plan::Plan> plan_team(const plan::TeamPlanRequest& t) const override {
    seen_->push_back(t);
    std::vector<plan::Plan> out = plan::Planner::plan_team(t);
    for (size_t i = 0; i < out.size(); ++i) {
      int place = 0;
      for (const plan::TeamMember& m : t.members) place += m.address < t.members[i].address ? 1 : 0;
      if (place > 0)
        out[i].steps.insert(out[i].steps.begin(), {BehaviorKind::kWheels, 2.0 * place});
    }
    return out;
  }

 private:
  std::shared_ptr<std::vector<plan::TeamPlanRequest>> seen_;
};

// Row i of the matrix (addresses ascending) takes target i: makes robots cross on purpose.
class IdentityAllocator : public alloc::Allocator {
 public:
  alloc::Solution solve(const alloc::CostMatrix& costs) override {
    alloc::Solution s;
    for (int i = 0; i < costs.rows(); ++i) s.assignment.push_back(i < costs.cols() ? i : -1);
    return s;
  }
};

struct Start {
  net::Cell cell;
  net::Dir dir = net::Dir::kN;
};

// A World and one AgentCore per robot, run in lockstep by the test thread.
class MotionRig {
 public:
  using PlannerFactory = std::function<std::unique_ptr<plan::Planner>()>;
  MotionRig(
      const std::string& arena, const std::vector<Start>& starts, AgentConfig base,
      PlannerFactory planner = [] { return std::make_unique<BfsPlanner>(); }) {
    registry_.add("identity", "row i takes target i",
                  [](const alloc::Params&) { return std::make_unique<IdentityAllocator>(); });
    SceneSpec scene;
    scene.arena = arena;
    scene.models_dir = GARCIA_MODELS_DIR;
    for (size_t i = 0; i < starts.size(); ++i) {
      RobotPlacement p;
      p.name = "r" + std::to_string(i);
      p.cell = starts[i].cell;
      p.yaw = maps::dir_to_yaw(starts[i].dir);
      scene.robots.push_back(p);
    }
    world_ = std::make_unique<World>(build_scene(scene));
    for (size_t i = 0; i < starts.size(); ++i) {
      AgentConfig a = base;
      a.address = address(static_cast<int>(i));
      a.name = "r" + std::to_string(i);
      a.grid = world_->grid();
      a.expected_robots = static_cast<int>(starts.size());  // decide only once all are known
      cores_.push_back(std::make_unique<AgentCore>(
          a, registry_, world_->hardware(static_cast<int>(i)), Rng(900 + i), planner()));
      cores_.back()->start(0);
    }
    starts_ = starts;
  }
  static std::string address(int i) { return "127.0.0." + std::to_string(10 + i); }
  World& world() { return *world_; }
  AgentCore& core(int i) { return *cores_.at(static_cast<size_t>(i)); }
  const DecisionRecord& decision(int i) { return core(i).result().decisions.at(0); }

  // The host's setup and BEGIN, as HostCore sends them, to every robot.
  void begin(const std::vector<net::Cell>& targets) {
    const maps::GridSpec g = world_->grid();
    for (size_t i = 0; i < cores_.size(); ++i) {
      auto to = [&](net::Body b) { pending_.push_back({i, {kHost, std::move(b)}}); };
      to(net::ControlMap{g.rows, g.cols});
      to(net::ControlLoc{starts_[i].cell, starts_[i].dir});
      to(net::ControlTar{targets});
      to(net::ControlBegin{});
    }
  }
  // Ticks until every robot has finished a decision and is idle, or `max_s` of sim time.
  bool run(double max_s) {
    const SimNanos end = world_->clock().now() + from_seconds(max_s);
    while (world_->clock().now() < end) {
      world_->tick();
      const SimNanos now = world_->clock().now();
      std::vector<std::pair<size_t, net::Message>> in;
      in.swap(pending_);
      for (auto& [to, m] : in) cores_[to]->on_message(m, net::Transport::kTcp, now);
      for (size_t i = 0; i < cores_.size(); ++i) {
        cores_[i]->on_tick(now);
        for (Outgoing& o : cores_[i]->take_outbox()) {
          for (size_t j = 0; j < cores_.size(); ++j) {
            if (j != i && (o.via == net::Transport::kUdp || o.to == address(static_cast<int>(j)))) {
              pending_.push_back({j, o.message});
            }
          }
        }
      }
      bool done = true;
      for (auto& c : cores_) {
        done = done && !c->result().decisions.empty() && c->phase() == AgentPhase::kIdle;
      }
      if (done) return true;
    }
    return false;
  }
  // Metres from robot i's true pose to the centre of `c`.
  double distance_to(int i, net::Cell c) {
    const Pose2 p = world_->true_pose(i);
    const maps::Point2 m = world_->grid().cell_center(c.row, c.col);
    return std::hypot(p.x - m.x, p.y - m.y);
  }

 private:
  alloc::AllocatorRegistry registry_;
  std::unique_ptr<World> world_;
  std::vector<std::unique_ptr<AgentCore>> cores_;
  std::vector<Start> starts_;
  std::vector<std::pair<size_t, net::Message>> pending_;
};

AgentConfig map_aware(const std::string& allocator = "column-decided") {
  AgentConfig a;
  a.allocator = allocator;
  a.beacon_min_s = 0.5;
  a.beacon_max_s = 1.0;
  return a;
}

std::string collisions_of(World& w) {
  std::string out;
  for (const CollisionEvent& c : w.collisions()) {
    out += c.robot_name + "-" + c.other + "@" + std::to_string(to_seconds(c.time)) + " ";
  }
  return out;
}

TEST(AgentMotionGeometry, FrontRangersAtACellCentreFacingAWallReadAboveTheArmingClearance) {
  // Cell (0, 0) of the obstacles arena facing North: the wall is on the cell's edge, 0.25 m
  // from the axle. A move ending here must not be cut short by that reading.
  SceneSpec scene;
  scene.arena = "obstacles";
  scene.models_dir = GARCIA_MODELS_DIR;
  RobotPlacement p;
  p.cell = {0, 0};
  p.yaw = maps::kYawNorth;
  scene.robots.push_back(p);
  RobotPlacement side;  // beside the north wall, facing East: the wall runs along its cell
  side.cell = {0, 2};
  side.yaw = 0;
  scene.robots.push_back(side);
  World w(build_scene(scene));
  w.run_for(0.3);
  const auto facing = w.body(0).rangers();
  const auto along = w.body(1).rangers();
  std::printf("facing the wall: front-left %.4f front-right %.4f m; wall alongside: %.4f %.4f\n",
              facing[0], facing[1], along[0], along[1]);
  for (int k = 0; k < 2; ++k) {
    EXPECT_GT(facing[static_cast<size_t>(k)], kRangerArmClearanceM + 0.03);
    EXPECT_LT(facing[static_cast<size_t>(k)], MotionReaction{}.front_threshold_m);
  }
  // The wall alongside is seen by the outward-angled left ranger, farther than the threshold.
  EXPECT_TRUE(along[0] == 0 || along[0] > MotionReaction{}.front_threshold_m + 0.05) << along[0];
}

TEST(AgentMotion, AMoveThatEndsFacingAWallIsNotCutShort) {
  MotionRig rig("obstacles", {{{2, 0}, net::Dir::kN}}, map_aware());
  rig.begin({{0, 0}});
  ASSERT_TRUE(rig.run(60));
  const DecisionRecord& d = rig.decision(0);
  EXPECT_EQ(d.outcome, "arrived") << d.detail;
  EXPECT_EQ(d.replans, 0);
  EXPECT_LT(rig.distance_to(0, {0, 0}), 0.05);
  EXPECT_EQ(collisions_of(rig.world()), "");
}

TEST(AgentMotion, AnObstacleMissingFromTheMapStopsTheMoveAndTheRobotDrivesAroundIt) {
  // No onboard map: the planner drives straight East through box_a (cell (2, 2)); the front
  // rangers stop the robot, it marks the cell and replans around it.
  MotionRig rig("obstacles", {{{2, 0}, net::Dir::kE}}, map_aware());
  rig.begin({{2, 3}});
  ASSERT_TRUE(rig.run(120));
  const DecisionRecord& d = rig.decision(0);
  EXPECT_EQ(d.outcome, "arrived") << d.detail;
  EXPECT_GE(d.replans, 1);
  bool ranger_stop = false;
  for (const BehaviorResult& b : d.behaviours) {
    ranger_stop = ranger_stop || b.status == BehaviorStatus::kFrontLeft ||
                  b.status == BehaviorStatus::kFrontRight;
  }
  EXPECT_TRUE(ranger_stop);
  EXPECT_LT(rig.distance_to(0, {2, 3}), 0.10);
  EXPECT_EQ(collisions_of(rig.world()), "");
}

TEST(AgentMotion, TheMapSteersThePlanAroundAKnownObstacleWithoutAStop) {
  auto occ = std::make_shared<maps::OccupancyMap>();
  occ->rows = 8;
  occ->cols = 8;
  occ->cells.assign(64, 0);
  occ->moves.assign(64 * maps::kCompassMoves, 0);
  occ->why.assign(64, "");
  occ->cells[2 * 8 + 2] = 1;
  occ->why[2 * 8 + 2] = "box_a";
  AgentConfig a = map_aware();
  a.occupancy = occ;
  MotionRig rig("obstacles", {{{2, 0}, net::Dir::kE}}, a);
  rig.begin({{2, 3}});
  ASSERT_TRUE(rig.run(120));
  const DecisionRecord& d = rig.decision(0);
  EXPECT_EQ(d.outcome, "arrived") << d.detail;
  EXPECT_EQ(d.replans, 0);
  EXPECT_EQ(collisions_of(rig.world()), "");
}

TEST(AgentMotion, AfterTheReplanLimitTheAttemptEndsGaveUpNamingTheCell) {
  // Target (1, 4) is inside the inner wall, which the (empty) map does not show.
  AgentConfig a = map_aware();
  a.reaction.max_replans = 2;
  MotionRig rig("obstacles", {{{1, 3}, net::Dir::kE}}, a);
  rig.begin({{1, 4}});
  ASSERT_TRUE(rig.run(300));
  const DecisionRecord& d = rig.decision(0);
  // Stop 1: replan 1 finds no path (the target is avoided), so the oldest avoided cell is
  // dropped (replan 2); stop 2 reaches the limit.
  EXPECT_EQ(d.outcome, "gave-up");
  EXPECT_EQ(d.replans, 2);
  EXPECT_EQ(d.detail, "gave up after 2 replans: last blocked cell (1, 4) (FRONT_LEFT)");
  EXPECT_EQ(collisions_of(rig.world()), "");
}

TEST(AgentMotion, TwoRobotsHeadOnOnOneRowBothReachTheOthersCell) {
  MotionRig rig("open-3x6", {{{1, 0}, net::Dir::kE}, {{1, 5}, net::Dir::kW}},
                map_aware("identity"));
  rig.begin({{1, 5}, {1, 0}});
  ASSERT_TRUE(rig.run(240)) << "no deadlock: both must finish in bounded time";
  for (int i = 0; i < 2; ++i) {
    const DecisionRecord& d = rig.decision(i);
    EXPECT_EQ(d.outcome, "arrived") << "robot " << i << ": " << d.detail;
    EXPECT_GE(d.replans, 1) << "robot " << i << " should have met the other";
  }
  EXPECT_LT(rig.distance_to(0, {1, 5}), 0.10);
  EXPECT_LT(rig.distance_to(1, {1, 0}), 0.10);
  EXPECT_EQ(collisions_of(rig.world()), "") << "the rangers stopped both before contact";
}

TEST(AgentMotion, ATeamPlannerGetsEveryRobotOfTheDecisionAndEachFollowsItsOwnPlanWaitsIncluded) {
  auto seen = std::make_shared<std::vector<plan::TeamPlanRequest>>();
  MotionRig rig("open-3x6", {{{0, 0}, net::Dir::kE}, {{2, 0}, net::Dir::kE}}, map_aware("identity"),
                [seen] { return std::make_unique<StaggeredTeamPlanner>(seen); });
  rig.begin({{0, 3}, {2, 3}});
  ASSERT_TRUE(rig.run(120));
  ASSERT_EQ(seen->size(), 2u);  // one request per robot, the same in both
  for (const plan::TeamPlanRequest& t : *seen) {
    ASSERT_EQ(t.members.size(), 2u);
    EXPECT_EQ(t.targets, (std::vector<net::Cell>{{0, 3}, {2, 3}}));
    for (int i = 0; i < 2; ++i) {
      const plan::TeamMember& m = t.members[static_cast<size_t>(i)];
      EXPECT_EQ(m.address, MotionRig::address(i));
      EXPECT_EQ(m.start, (net::Cell{2 * i, 0}));
      EXPECT_EQ(m.facing, net::Dir::kE);
      EXPECT_EQ(m.target, i);
      EXPECT_FALSE(m.start_yaw.has_value());  // the others do not know it
    }
  }
  for (int i = 0; i < 2; ++i) {
    const DecisionRecord& d = rig.decision(i);
    EXPECT_EQ(d.outcome, "arrived") << d.detail;
    ASSERT_FALSE(d.behaviours.empty());
    EXPECT_EQ(d.behaviours.front().kind, i == 0 ? BehaviorKind::kMove : BehaviorKind::kWheels);
    EXPECT_EQ(d.behaviours.front().status, BehaviorStatus::kNormal);
  }
  // The second robot started its first move 2 s after the first one did.
  const double lag =
      to_seconds(rig.decision(1).behaviours[1].started - rig.decision(0).behaviours[0].started);
  EXPECT_NEAR(lag, 2.0, 0.1);
}

TEST(AgentMotionBuiltIn, AstarDrivesAroundAnObstacleMissingFromTheMap) {
  MotionRig rig("obstacles", {{{2, 0}, net::Dir::kE}}, map_aware(),
                [] { return plan::make_planner("astar"); });
  rig.begin({{2, 3}});
  ASSERT_TRUE(rig.run(120));
  const DecisionRecord& d = rig.decision(0);
  EXPECT_EQ(d.outcome, "arrived") << d.detail;
  EXPECT_GE(d.replans, 1);
  EXPECT_LT(rig.distance_to(0, {2, 3}), 0.10);
  EXPECT_EQ(collisions_of(rig.world()), "");
}

TEST(AgentMotionBuiltIn, AstarHeadOnPairResolves) {
  MotionRig rig("open-3x6", {{{1, 0}, net::Dir::kE}, {{1, 5}, net::Dir::kW}}, map_aware("identity"),
                [] { return plan::make_planner("astar"); });
  rig.begin({{1, 5}, {1, 0}});
  ASSERT_TRUE(rig.run(240));
  for (int i = 0; i < 2; ++i) {
    EXPECT_EQ(rig.decision(i).outcome, "arrived") << i << ": " << rig.decision(i).detail;
  }
  EXPECT_LT(rig.distance_to(0, {1, 5}), 0.10);
  EXPECT_LT(rig.distance_to(1, {1, 0}), 0.10);
}

TEST(AgentMotionBuiltIn, PrioritizedSwapOnOneRowReachesWithoutContact) {
  MotionRig rig("open-3x6", {{{1, 0}, net::Dir::kE}, {{1, 5}, net::Dir::kW}}, map_aware("identity"),
                [] { return plan::make_planner("prioritized"); });
  rig.begin({{1, 5}, {1, 0}});
  ASSERT_TRUE(rig.run(240));
  for (int i = 0; i < 2; ++i) {
    EXPECT_EQ(rig.decision(i).outcome, "arrived") << i << ": " << rig.decision(i).detail;
  }
  EXPECT_LT(rig.distance_to(0, {1, 5}), 0.10);
  EXPECT_LT(rig.distance_to(1, {1, 0}), 0.10);
  EXPECT_EQ(collisions_of(rig.world()), "");
}

// A 5 x 5 map over a 4 x 4 table (cells (0..3, 0..3)): column 4 and row 4 are beyond the edge.
std::string small_table_arena() {
  const auto path = std::filesystem::path(::testing::TempDir()) / "reaction-table.xml";
  std::ofstream f(path);
  f << R"(<mujoco model="small-table">
  <custom><numeric name="garcia_grid" data="5 5 0.5 -1.25 1.25 0.75"/></custom>
  <worldbody>
    <light name="sun" directional="true" pos="0 0 6" dir="0 0 -1"/>
    <geom name="floor" type="plane" size="4 4 0.1" contype="1" conaffinity="3"/>
    <geom name="table" type="box" pos="-0.25 0.25 0.375" size="1.0 1.0 0.375" contype="1"
          conaffinity="3"/>
  </worldbody>
</mujoco>)";
  return path.string();
}

TEST(AgentMotion, ARobotSentBeyondTheTableEdgeStopsOnTheTableWithLedge) {
  MotionRig rig(small_table_arena(), {{{1, 1}, net::Dir::kE}}, map_aware());
  rig.world().run_for(0.2);
  const double z0 = rig.world().true_z(0);
  rig.begin({{1, 4}});
  ASSERT_TRUE(rig.run(120));
  const DecisionRecord& d = rig.decision(0);
  EXPECT_EQ(d.outcome, "ledge") << d.detail;
  EXPECT_EQ(d.detail, "stopped at the table edge in front of cell (1, 4)");
  EXPECT_NEAR(rig.world().true_z(0), z0, 0.005);
  EXPECT_TRUE(rig.world().falls().empty());
  EXPECT_LT(rig.world().true_pose(0).x, 0.75);  // the table's east edge
}

TEST(AgentMotion, AnEdgeOnTheWayIsDrivenAroundWhenAnotherWayReachesTheTarget) {
  // The map blocks (2, 3) and knows nothing of the edge, so the first shortest path from (1, 3)
  // to (3, 3) runs through column 4, off the table. The edge detectors stop the robot; it
  // marks (1, 4) and takes the other way, on the table.
  auto occ = std::make_shared<maps::OccupancyMap>();
  occ->rows = 5;
  occ->cols = 5;
  occ->cells.assign(25, 0);
  occ->moves.assign(25 * maps::kCompassMoves, 0);
  occ->why.assign(25, "");
  occ->cells[2 * 5 + 3] = 1;
  AgentConfig a = map_aware();
  a.occupancy = occ;
  MotionRig rig(small_table_arena(), {{{1, 3}, net::Dir::kS}}, a);
  rig.begin({{3, 3}});
  ASSERT_TRUE(rig.run(120));
  const DecisionRecord& d = rig.decision(0);
  EXPECT_EQ(d.outcome, "arrived") << d.detail;
  EXPECT_EQ(d.replans, 1);
  bool edge = false;
  for (const BehaviorResult& b : d.behaviours) {
    edge = edge || b.status == BehaviorStatus::kFallLeft || b.status == BehaviorStatus::kFallRight;
  }
  EXPECT_TRUE(edge);
  EXPECT_TRUE(rig.world().falls().empty());
  EXPECT_LT(rig.distance_to(0, {3, 3}), 0.10);
}

TEST(AgentMotion, OpenLoopPlannersDoNotReact) {
  // thesis-grid: today's behaviour, every step queued at once, no replan after a stop.
  alloc::AllocatorRegistry registry;
  SceneSpec scene;
  scene.arena = "obstacles";
  scene.models_dir = GARCIA_MODELS_DIR;
  RobotPlacement p;
  p.cell = {2, 0};
  p.yaw = 0;
  scene.robots.push_back(p);
  World w(build_scene(scene));
  AgentConfig a = map_aware();
  a.address = "127.0.0.10";
  a.grid = w.grid();
  AgentCore core(a, registry, w.hardware(0), Rng(1));
  core.start(0);
  for (net::Body b :
       std::vector<net::Body>{net::ControlMap{8, 8}, net::ControlLoc{{2, 0}, net::Dir::kE},
                              net::ControlTar{{{2, 3}}}, net::ControlBegin{}}) {
    core.on_message({kHost, b}, net::Transport::kTcp, 0);
  }
  while (w.clock().now() < from_seconds(60) && core.result().decisions.empty()) {
    w.tick();
    core.on_tick(w.clock().now());
  }
  ASSERT_EQ(core.result().decisions.size(), 1u);
  const DecisionRecord& d = core.result().decisions[0];
  EXPECT_EQ(d.outcome, "blocked");  // it drove into box_a: STALL, the rest WONTEXECUTE
  EXPECT_EQ(d.replans, 0);
  EXPECT_FALSE(w.collisions().empty());
}

}  // namespace
}  // namespace garcia::agents
