// The tiled world (physics/tile_set.h) against the one-model world: the same motion across a
// border, collisions and ranger readings across it, and results that do not depend on the
// threads stepping the tiles.
#include "physics/tile_set.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <numbers>
#include <stdexcept>

#include "cli/demo_drive.h"
#include "physics/placements.h"
#include "physics_test_support.h"

namespace garcia {
namespace {

using testing::at;
using testing::deg;

class TileSetTest : public testing::PhysicsTest {};

SceneSpec spec_of(const std::string& arena, std::vector<RobotPlacement> robots) {
  SceneSpec spec;
  spec.arena = arena;
  spec.models_dir = GARCIA_MODELS_DIR;
  spec.robots = std::move(robots);
  return spec;
}

WorldConfig tiled(const std::string& layout, int threads = 1) {
  WorldConfig c;
  c.tiles.layout = layout;
  c.tiles.threads = threads;
  return c;
}

void run_idle(World& w, double max_s = 30) {
  w.run_until(
      [&] {
        for (int i = 0; i < w.num_robots(); ++i) {
          if (!w.body(i).idle()) return false;
        }
        return true;
      },
      max_s);
  w.run_for(0.2);
}

TEST_F(TileSetTest, OneTileIsTheOneModelWorldBitForBit) {
  const SceneSpec spec = spec_of("open-8x8", {at(-1, 0, maps::kYawEast), at(1, 0.5, maps::kYawNorth)});
  World a(build_scene(spec), WorldConfig{});
  World b(spec, tiled("1"));
  EXPECT_EQ(b.tiles(), nullptr);
  for (World* w : {&a, &b}) {
    w->body(0).queue_move(1.0);
    w->body(1).queue_pivot(std::numbers::pi / 2);
    run_idle(*w);
  }
  ASSERT_EQ(a.model()->nq, b.model()->nq);
  EXPECT_EQ(std::memcmp(a.data()->qpos, b.data()->qpos, sizeof(mjtNum) * a.model()->nq), 0);
}

TEST_F(TileSetTest, AMoveAcrossATileBorderEndsWhereItEndsInOneModel) {
  // open-8x8 is x in [-2, 2]; 2x1 tiles meet at x = 0.
  const SceneSpec spec =
      spec_of("open-8x8", {at(-0.5, 0.25, maps::kYawEast), at(1.25, -1.25, maps::kYawNorth)});
  World one(build_scene(spec), WorldConfig{});
  World two(spec, tiled("2x1"));
  ASSERT_NE(two.tiles(), nullptr);
  EXPECT_EQ(two.tiles()->owner(0), 0);
  for (World* w : {&one, &two}) {
    w->body(0).queue_move(1.0);
    run_idle(*w);
  }
  EXPECT_EQ(two.tiles()->owner(0), 1) << "robot 0 drove into the east tile";
  EXPECT_EQ(two.tiles()->stats().handovers, 1u);
  const Pose2 p1 = one.true_pose(0), p2 = two.true_pose(0);
  EXPECT_NEAR(p2.x, 0.5, 0.01);
  EXPECT_NEAR(p2.x, p1.x, 0.001);
  EXPECT_NEAR(p2.y, p1.y, 0.001);
  EXPECT_NEAR(deg(testing::angle_diff(p2.yaw, p1.yaw)), 0.0, 0.1);
  EXPECT_EQ(one.body(0).encoders(), two.body(0).encoders());
  ASSERT_FALSE(two.body(0).take_results().empty());
  EXPECT_NEAR(two.path_length(0), one.path_length(0), 0.001);
  EXPECT_EQ(two.stats().mujoco_warnings, 0);
}

// Across a border each robot meets the other's ghost, which its own tile cannot push: both
// stop nose to nose (in one model the two push each other about; see tile_set.h).
TEST_F(TileSetTest, RobotsMeetingAcrossABorderCollideOnceAndDoNotPassThrough) {
  const SceneSpec spec = spec_of("open-8x8", {at(-0.6, 0, maps::kYawEast), at(0.6, 0, maps::kYawWest)});
  World w(spec, tiled("2x1"));
  ASSERT_NE(w.tiles()->owner(0), w.tiles()->owner(1));
  w.body(0).queue_move(1.0);
  w.body(1).queue_move(1.0);
  run_idle(w);
  ASSERT_EQ(w.collisions().size(), 1u);
  EXPECT_EQ(w.collisions()[0].robot, 0);
  EXPECT_EQ(w.collisions()[0].other_robot, 1);
  // Noses 0.107 m ahead of the axles: touching noses are 0.214 m apart.
  EXPECT_GT(w.true_pose(1).x - w.true_pose(0).x, 0.2);
  EXPECT_LT(w.true_pose(1).x - w.true_pose(0).x, 0.25) << "they did meet";
  EXPECT_LT(w.true_pose(0).x, 0.0 + TileSet::kHandoverMargin);
}

TEST_F(TileSetTest, ARangerSeesARobotOfTheNextTileAsInOneModel) {
  // Robot 1 stands just inside the east tile, broadside on, about 0.23 m ahead of robot 0's
  // front-left ranger (its chassis spans x -0.047..0.147, y -0.065..0.207).
  const SceneSpec spec = spec_of("open-8x8", {at(-0.35, 0, maps::kYawEast), at(0.05, 0.1, maps::kYawNorth)});
  World one(build_scene(spec), WorldConfig{});
  World two(spec, tiled("2x1"));
  ASSERT_NE(two.tiles()->owner(0), two.tiles()->owner(1));
  one.run_for(0.1);
  two.run_for(0.1);
  const auto a = one.body(0).rangers(), b = two.body(0).rangers();
  EXPECT_GT(a[static_cast<int>(Ranger::kFrontLeft)], 0.0) << "the one-model robot sees it";
  for (int k = 0; k < kNumRangers; ++k) EXPECT_NEAR(a[k], b[k], 1e-4) << "ranger " << k;
}

TEST_F(TileSetTest, ResultsDoNotDependOnTheThreadsSteppingTheTiles) {
  SceneSpec spec;
  spec.arena = "open-16x16";
  spec.models_dir = GARCIA_MODELS_DIR;
  spec.robots = spread_placements(arena_grid(spec.arena, spec.models_dir), 24);
  auto run = [&](int threads) {
    World w(spec, tiled("2x2", threads));
    std::vector<cli::SquarePatrol> patrols(24, cli::SquarePatrol(1.5));
    for (int t = 0; t < 600; ++t) {
      for (int i = 0; i < 24; ++i) patrols[static_cast<size_t>(i)].update(w.body(i));
      w.tick();
    }
    std::vector<double> out;
    for (int i = 0; i < 24; ++i) {
      const Pose2 p = w.true_pose(i);
      out.insert(out.end(), {p.x, p.y, p.yaw});
    }
    out.push_back(static_cast<double>(w.tiles()->stats().handovers));
    return out;
  };
  const auto a = run(1), b = run(2);
  ASSERT_EQ(a.size(), b.size());
  EXPECT_EQ(std::memcmp(a.data(), b.data(), a.size() * sizeof(double)), 0);
  EXPECT_GT(a.back(), 0) << "patrols of 1.5 m on 2 m tiles cross borders";
}

TEST_F(TileSetTest, TheTiledWorldTellsHowItIsCut) {
  SceneSpec spec;
  spec.arena = "open-16x16";
  spec.models_dir = GARCIA_MODELS_DIR;
  spec.robots = spread_placements(arena_grid(spec.arena, spec.models_dir), 40);
  World w(spec, tiled("2x2"));
  const TileStats s = w.tiles()->stats();
  EXPECT_EQ(s.tiles, 4);
  EXPECT_EQ(s.slots, 40 + 4 * TileConfig{}.spare)
      << "each tile: its own robots and the spare slots";
  EXPECT_GT(s.most_ghosts, 0) << "robots near the borders are ghosts next door";
  EXPECT_EQ(s.nv, 8 * s.slots) << "ghosts have no dofs";
  EXPECT_EQ(w.scene().robots.size(), 40u);
  EXPECT_EQ(w.body(7).name(), "r7");
}

TEST_F(TileSetTest, ATileThatRunsOutOfSlotsIsRecompiledLargerAndNothingIsLost) {
  // Six robots in the west tile drive into the east one, which starts with the spare slots only.
  std::vector<RobotPlacement> robots;
  for (int i = 0; i < 6; ++i) robots.push_back(at(-0.5, -1.5 + 0.55 * i, maps::kYawEast));
  const SceneSpec spec = spec_of("open-8x8", robots);
  WorldConfig c = tiled("2x1");
  c.tiles.halo = 0.3;  // not ghosts next door at the start: the east tile has 2 ghost slots
  c.tiles.spare = 2;
  World one(build_scene(spec), WorldConfig{});
  World two(spec, c);
  for (World* w : {&one, &two}) {
    for (int i = 0; i < 6; ++i) w->body(i).queue_move(1.0);
    run_idle(*w);
  }
  const TileStats st = two.tiles()->stats();
  EXPECT_GE(st.regrown, 2) << "the east tile grew for robots and for ghosts";
  EXPECT_EQ(st.handovers, 6u);
  for (int i = 0; i < 6; ++i) {
    EXPECT_EQ(two.tiles()->owner(i), 1) << "robot " << i;
    EXPECT_NEAR(two.true_pose(i).x, one.true_pose(i).x, 0.001) << "robot " << i;
    EXPECT_NEAR(two.true_pose(i).y, one.true_pose(i).y, 0.001) << "robot " << i;
    EXPECT_EQ(two.body(i).encoders(), one.body(i).encoders()) << "robot " << i;
  }
  EXPECT_TRUE(two.collisions().empty());
  EXPECT_EQ(two.stats().mujoco_warnings, 0);
}

TEST_F(TileSetTest, BadTileSettingsAreRefusedByName) {
  const SceneSpec spec = spec_of("open-8x8", {at(0, 0, maps::kYawEast)});
  WorldConfig c = tiled("2x1");
  c.tiles.spare = 0;
  EXPECT_THROW(World(spec, c), std::invalid_argument);
  c = tiled("2x1");
  c.tiles.halo = -1;
  EXPECT_THROW(World(spec, c), std::invalid_argument);
  EXPECT_THROW(World(spec, tiled("0x1")), std::invalid_argument);
  EXPECT_THROW(World(spec, tiled("2x1", 0)), std::invalid_argument);
}

}  // namespace
}  // namespace garcia
