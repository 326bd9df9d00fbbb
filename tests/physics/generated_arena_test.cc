#include "physics/generated_arena.h"

#include <mujoco/mujoco.h>

#include <cmath>
#include <string>

#include "physics/scene_builder.h"
#include "physics_test_support.h"

namespace garcia {
namespace {

class GeneratedArenaTest : public testing::PhysicsTest {};

TEST_F(GeneratedArenaTest, NamesOfTheFormOpenRxCGiveTheirSize) {
  const auto s = generated_arena_size("open-12x9");
  ASSERT_TRUE(s.has_value());
  EXPECT_EQ(s->rows, 12);
  EXPECT_EQ(s->cols, 9);
  const auto big = generated_arena_size("open-100x1");
  ASSERT_TRUE(big.has_value());
  EXPECT_EQ(big->rows, 100);
  EXPECT_EQ(big->cols, 1);
}

TEST_F(GeneratedArenaTest, OtherNamesAreNotGenerated) {
  for (const char* name : {"thesis-10x8", "open", "open-", "open-12x", "open-x9", "open-1x2x3",
                           "open-+3x4", "open--3x4", "open-3 x4", "open-3x4.xml", "Open-3x4"}) {
    EXPECT_FALSE(generated_arena_size(name).has_value()) << name;
  }
}

TEST_F(GeneratedArenaTest, SizesOutsideTheMapLimitAreRefusedWithTheLimit) {
  for (const char* name : {"open-0x5", "open-5x0", "open-101x5", "open-5x1000"}) {
    try {
      generated_arena_size(name);
      ADD_FAILURE() << name << " was accepted";
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find("1..100"), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find(name), std::string::npos) << e.what();
    }
  }
}

TEST_F(GeneratedArenaTest, GridMatchesTheShippedOpenFortyByForty) {
  const maps::GridSpec file = read_arena_grid(std::string(GARCIA_MODELS_DIR) + "/arenas/open-40x40.xml");
  const maps::GridSpec gen = generated_arena_grid({40, 40});
  EXPECT_EQ(gen.rows, file.rows);
  EXPECT_EQ(gen.cols, file.cols);
  EXPECT_DOUBLE_EQ(gen.square, file.square);
  EXPECT_DOUBLE_EQ(gen.origin_x, file.origin_x);
  EXPECT_DOUBLE_EQ(gen.origin_y, file.origin_y);
  EXPECT_DOUBLE_EQ(gen.surface_z, file.surface_z);
}

TEST_F(GeneratedArenaTest, CompilesWithRobotsAndIsWalledOnItsGridEdges) {
  SceneSpec spec;
  spec.arena = "open-6x4";
  spec.models_dir = GARCIA_MODELS_DIR;
  for (const Cell c : {Cell{0, 0}, Cell{5, 3}}) {
    RobotPlacement p;
    p.cell = c;
    spec.robots.push_back(p);
  }
  const Scene scene = build_scene(spec);
  EXPECT_EQ(scene.arena_name, "open-6x4");
  EXPECT_EQ(scene.grid.rows, 6);
  EXPECT_EQ(scene.grid.cols, 4);
  ASSERT_EQ(scene.robots.size(), 2u);
  const mjModel* m = scene.model.get();
  const int north = mj_name2id(m, mjOBJ_GEOM, "wall_north");
  const int east = mj_name2id(m, mjOBJ_GEOM, "wall_east");
  ASSERT_GE(north, 0);
  ASSERT_GE(east, 0);
  // The wall's inner face lies on the grid's edge: north at origin_y, east at x0 + width.
  EXPECT_NEAR(m->geom_pos[3 * north + 1] - m->geom_size[3 * north + 1], scene.grid.origin_y, 1e-9);
  EXPECT_NEAR(m->geom_pos[3 * east + 0] - m->geom_size[3 * east + 0],
              scene.grid.origin_x + scene.grid.width(), 1e-9);
  // The robots stand at their cell centres.
  EXPECT_NEAR(scene.robots[1].start.x, scene.grid.cell_center_x(3), 1e-9);
  EXPECT_NEAR(scene.robots[1].start.y, scene.grid.cell_center_y(5), 1e-9);
  EXPECT_EQ(arena_grid("open-6x4", GARCIA_MODELS_DIR).rows, 6);
  EXPECT_EQ(arena_stem("open-6x4", GARCIA_MODELS_DIR), "open-6x4");
  EXPECT_EQ(resolve_arena_path("open-6x4", GARCIA_MODELS_DIR), "");
}

TEST_F(GeneratedArenaTest, AShippedFileOfTheSameNameWins) {
  EXPECT_NE(resolve_arena_path("open-40x40", GARCIA_MODELS_DIR), "");
}

TEST_F(GeneratedArenaTest, UnknownArenaMessageNamesTheGeneratedForm) {
  try {
    resolve_arena_path("no-such-arena", GARCIA_MODELS_DIR);
    ADD_FAILURE() << "accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("open-RxC"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace garcia
