// Tests of src/physics/occupancy_grid.*: the occupancy map of small arenas written here (a box
// in one cell, a thin wall on a cell edge, a pillar a diagonal would cut, a table smaller than
// the map) and of the shipped arenas.
#include "physics/occupancy_grid.h"

#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <set>

#include "physics_test_support.h"

namespace garcia {
namespace {

class OccupancyGridTest : public testing::PhysicsTest {};

using maps::OccupancyMap;
constexpr int kN = 0, kNE = 1, kE = 2, kSE = 3, kS = 4, kSW = 5, kW = 6, kNW = 7;

// A scene of the arena written from `worldbody` on a rows x cols grid of 0.5 m cells whose
// north-west corner is the world origin, with one robot at (row0, col0).
Scene inline_scene(const std::string& worldbody, int rows, int cols, Cell robot = {0, 0},
                   double z0 = 0) {
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / ("garcia-occupancy-" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const std::string arena = (dir / "arena.xml").string();
  std::ofstream(arena) << "<mujoco model=\"inline\"><custom><numeric name=\"garcia_grid\" data=\""
                       << rows << " " << cols << " 0.5 0 0 " << z0 << "\"/></custom><worldbody>"
                       << worldbody << "</worldbody></mujoco>";
  SceneSpec spec;
  spec.arena = arena;
  spec.models_dir = GARCIA_MODELS_DIR;
  RobotPlacement p;
  p.cell = robot;
  spec.robots.push_back(p);
  Scene scene = build_scene(spec);
  std::filesystem::remove_all(dir);
  return scene;
}

const char* kFloor =
    R"(<geom name="floor" type="plane" size="5 5 0.1" contype="1" conaffinity="3"/>)";

std::set<std::pair<int, int>> blocked_cells(const maps::OccupancyMap& m) {
  std::set<std::pair<int, int>> out;
  for (int r = 0; r < m.rows; ++r) {
    for (int c = 0; c < m.cols; ++c) {
      if (m.blocked({r, c})) out.insert({r, c});
    }
  }
  return out;
}

TEST_F(OccupancyGridTest, ABoxInOneCellBlocksItAndNotItsNeighbours) {
  // A 0.2 m box at the centre of cell (2, 2) of a 5 x 5 map (centre x 1.25, y -1.25).
  const Scene scene = inline_scene(std::string(kFloor) +
                                       R"(<geom name="crate" type="box" pos="1.25 -1.25 0.1"
                                          size="0.1 0.1 0.1"/>)",
                                   5, 5);
  const maps::OccupancyMap m = build_occupancy(scene);
  ASSERT_EQ(m.rows, 5);
  ASSERT_EQ(m.cols, 5);
  EXPECT_EQ(blocked_cells(m), (std::set<std::pair<int, int>>{{2, 2}}));
  EXPECT_EQ(m.reason({2, 2}), "crate");
  EXPECT_EQ(m.reason({2, 1}), "");
  EXPECT_EQ(m.blocked_count(), 1);
  // Into and out of the box's cell: blocked, from every side.
  for (int k = 0; k < maps::kCompassMoves; ++k) EXPECT_TRUE(m.move_blocked({2, 2}, k)) << k;
  EXPECT_TRUE(m.move_blocked({1, 2}, kS));
  EXPECT_TRUE(m.move_blocked({3, 3}, kNW));
  // Past it, a cell away from its edges: free (0.4 m between the box and the row-1 centre line;
  // the diagonal from (1, 2) to (2, 3) keeps 0.21 m from the box's corner).
  EXPECT_FALSE(m.move_blocked({1, 1}, kE));
  EXPECT_FALSE(m.move_blocked({1, 2}, kSE));
  EXPECT_FALSE(m.move_blocked({2, 1}, kN));
  EXPECT_FALSE(m.move_blocked({0, 0}, kSE));
}

TEST_F(OccupancyGridTest, AThinWallOnACellEdgeBlocksTheMoveAcrossItNotTheCells) {
  // A 1 cm wall on the edge x = 0.5 between (0, 0) and (0, 1), as long as the cell. Both
  // centres are 0.245 m from its faces: more than the chassis's reach (0.191 m) plus 0.03.
  const Scene scene = inline_scene(std::string(kFloor) +
                                       R"(<geom name="fence" type="box" pos="0.5 -0.25 0.1"
                                          size="0.005 0.25 0.1"/>)",
                                   3, 3);
  const maps::OccupancyMap m = build_occupancy(scene);
  EXPECT_TRUE(blocked_cells(m).empty());
  EXPECT_TRUE(m.move_blocked({0, 0}, kE));
  EXPECT_TRUE(m.move_blocked({0, 1}, kW));
  // The diagonals through the wall's south end touch it; the row below passes 0.25 m clear.
  EXPECT_TRUE(m.move_blocked({0, 0}, kSE));
  EXPECT_TRUE(m.move_blocked({1, 0}, kNE));
  EXPECT_FALSE(m.move_blocked({1, 0}, kE));
  EXPECT_FALSE(m.move_blocked({1, 1}, kW));
  EXPECT_FALSE(m.move_blocked({0, 0}, kS));
  EXPECT_FALSE(m.move_blocked({0, 1}, kE));
  // A wider margin than the gap (0.245 - 0.191 = 0.054 m) blocks both cells, naming the wall.
  OccupancyOptions wide;
  wide.margin_m = 0.08;
  const maps::OccupancyMap w = build_occupancy(scene, 0, wide);
  EXPECT_TRUE(w.blocked({0, 0}));
  EXPECT_TRUE(w.blocked({0, 1}));
  EXPECT_EQ(w.reason({0, 1}), "fence");
  EXPECT_FALSE(w.blocked({2, 0}));
}

TEST_F(OccupancyGridTest, ADiagonalMayNotCutAPillarsCorner) {
  // A square pillar filling cell (0, 1) of a 2 x 2 map. (0, 0) and (1, 1) keep 0.25 m from it;
  // the diagonal between them passes through its south-west corner, the L around it does not.
  const Scene scene = inline_scene(std::string(kFloor) +
                                       R"(<geom name="pillar" type="box" pos="0.75 -0.25 0.1"
                                          size="0.25 0.25 0.1"/>)",
                                   2, 2, {1, 0});
  const maps::OccupancyMap m = build_occupancy(scene);
  EXPECT_EQ(blocked_cells(m), (std::set<std::pair<int, int>>{{0, 1}}));
  EXPECT_TRUE(m.move_blocked({0, 0}, kSE));
  EXPECT_TRUE(m.move_blocked({1, 1}, kNW));
  EXPECT_FALSE(m.move_blocked({0, 0}, kS));
  EXPECT_FALSE(m.move_blocked({1, 0}, kE));
  EXPECT_FALSE(m.move_blocked({1, 1}, kW));
  EXPECT_FALSE(m.move_blocked({1, 0}, kN));
  // A round pillar of radius 0.1 m on the same corner: the cells stay free (0.25 * sqrt 2 - 0.1
  // = 0.25 m from their centres), both diagonals through it are blocked, the sides are not.
  const Scene round = inline_scene(std::string(kFloor) +
                                       R"(<geom name="post" type="cylinder" pos="0.5 -0.5 0.1"
                                          size="0.1 0.1"/>)",
                                   2, 2, {1, 0});
  const maps::OccupancyMap r = build_occupancy(round);
  EXPECT_TRUE(blocked_cells(r).empty());
  EXPECT_TRUE(r.move_blocked({0, 0}, kSE));
  EXPECT_TRUE(r.move_blocked({0, 1}, kSW));
  EXPECT_FALSE(r.move_blocked({0, 0}, kE));
  EXPECT_FALSE(r.move_blocked({0, 0}, kS));
}

TEST_F(OccupancyGridTest, MovesOffTheMapAreBlocked) {
  const Scene scene = inline_scene(kFloor, 2, 3);
  const maps::OccupancyMap m = build_occupancy(scene);
  EXPECT_EQ(m.blocked_count(), 0);
  EXPECT_TRUE(m.move_blocked({0, 0}, kN));
  EXPECT_TRUE(m.move_blocked({0, 0}, kW));
  EXPECT_TRUE(m.move_blocked({0, 0}, kNE));
  EXPECT_TRUE(m.move_blocked({1, 2}, kSE));
  EXPECT_TRUE(m.move_blocked({1, 2}, kE));
  EXPECT_FALSE(m.move_blocked({0, 0}, kSE));
  EXPECT_FALSE(m.move_blocked({1, 2}, kNW));
}

TEST_F(OccupancyGridTest, ACellWithNoGroundUnderItIsBlocked) {
  // A table top 0.75 m up under columns 0 and 1 of a 2 x 3 map; column 2 is over the floor.
  const Scene scene = inline_scene(std::string(kFloor) +
                                       R"(<geom name="table" type="box" pos="0.5 -0.5 0.375"
                                          size="0.5 0.5 0.375" contype="1" conaffinity="3"/>)",
                                   2, 3, {0, 0}, 0.75);
  const maps::OccupancyMap m = build_occupancy(scene);
  EXPECT_EQ(blocked_cells(m), (std::set<std::pair<int, int>>{{0, 2}, {1, 2}}));
  EXPECT_EQ(m.reason({1, 2}), "no floor");
  EXPECT_TRUE(m.move_blocked({0, 1}, kE));
  EXPECT_TRUE(m.move_blocked({1, 1}, kNE));
  EXPECT_FALSE(m.move_blocked({0, 1}, kW));
}

TEST_F(OccupancyGridTest, ShippedArenas) {
  // The obstacles arena (models/arenas/obstacles.xml names the same cells in its comment).
  // box_a fills cell (2, 2) exactly; box_b (y -0.6 .. -0.4) lies across rows 4 and 5 of
  // columns 5 and 6; the inner wall runs through the centres of (0, 4) .. (2, 4); pillar_a
  // stands on the centre of (6, 1), pillar_b on the edge between (6, 5) and (7, 5), the ball on
  // the centre of (4, 3). Their neighbours keep 0.25 m from them: free.
  SceneSpec spec;
  spec.arena = "obstacles";
  spec.models_dir = GARCIA_MODELS_DIR;
  spec.robots.push_back(RobotPlacement{"r0", {7, 0}, maps::kYawNorth, {}});
  const maps::OccupancyMap m = build_occupancy(build_scene(spec));
  EXPECT_EQ(blocked_cells(m), (std::set<std::pair<int, int>>{{0, 4},
                                                             {1, 4},
                                                             {2, 4},
                                                             {2, 2},
                                                             {4, 3},
                                                             {4, 5},
                                                             {4, 6},
                                                             {5, 5},
                                                             {5, 6},
                                                             {6, 1},
                                                             {6, 5},
                                                             {7, 5}}));
  EXPECT_EQ(m.reason({1, 4}), "inner_wall");
  EXPECT_EQ(m.reason({7, 5}), "pillar_b");
  EXPECT_EQ(m.reason({5, 6}), "box_b");
  // Round the inner wall's south end: the diagonal from (2, 3) to (3, 4) passes 0.16 m from it
  // (the chassis's side 0.07 m): free, as is the row below; into the wall's cells: blocked.
  EXPECT_FALSE(m.move_blocked({2, 3}, kSE));
  EXPECT_FALSE(m.move_blocked({3, 3}, kE));
  EXPECT_TRUE(m.move_blocked({3, 3}, kNE));
  EXPECT_TRUE(m.move_blocked({2, 3}, kE));
  // The thesis's map, the table top and a generated open field: nothing blocked, every move
  // that stays on the map free.
  for (const std::string arena : {"thesis-10x8", "tabletop", "open-12x9"}) {
    spec.arena = arena;
    spec.robots[0].cell = {0, 0};
    const maps::OccupancyMap open = build_occupancy(build_scene(spec));
    EXPECT_EQ(open.blocked_count(), 0) << arena;
    int free_moves = 0;
    for (int r = 0; r < open.rows; ++r) {
      for (int c = 0; c < open.cols; ++c) {
        for (int k = 0; k < maps::kCompassMoves; ++k) {
          const bool on_map = open.inside({r + maps::kMoveDRow[static_cast<size_t>(k)],
                                           c + maps::kMoveDCol[static_cast<size_t>(k)]});
          EXPECT_EQ(open.move_blocked({r, c}, k), !on_map) << arena << " " << r << "," << c;
          free_moves += on_map;
        }
      }
    }
    EXPECT_GT(free_moves, 0);
  }
}

TEST_F(OccupancyGridTest, RefusesBadOptions) {
  const Scene scene = inline_scene(kFloor, 1, 1);
  OccupancyOptions o;
  o.margin_m = -0.1;
  EXPECT_THROW(build_occupancy(scene, 0, o), std::invalid_argument);
  o = {};
  o.heading_step_deg = 0;
  EXPECT_THROW(build_occupancy(scene, 0, o), std::invalid_argument);
  o = {};
  o.sweep_step_m = 0;
  EXPECT_THROW(build_occupancy(scene, 0, o), std::invalid_argument);
  EXPECT_THROW(build_occupancy(scene, 1), std::invalid_argument);
}

}  // namespace
}  // namespace garcia
