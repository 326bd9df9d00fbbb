// Tests of src/physics/static_sight.*: sight lines for the radio's walls on the shipped
// obstacles arena -- walls, boxes, pillars and a sphere block; open floor and robots do not.
#include "physics/static_sight.h"

#include "physics_test_support.h"

namespace garcia {
namespace {

class StaticSightTest : public testing::PhysicsTest {};

// The obstacles arena (8 x 8 cells of 0.5 m) with one robot at cell (7, 0).
World obstacles_world() {
  SceneSpec spec;
  spec.arena = "obstacles";
  spec.models_dir = GARCIA_MODELS_DIR;
  RobotPlacement p;
  p.cell = {7, 0};
  spec.robots.push_back(p);
  return World(build_scene(spec));
}

bool blocked(const StaticSight& s, const maps::GridSpec& g, Cell a, Cell b) {
  const maps::Point2 p = g.cell_center(a.row, a.col), q = g.cell_center(b.row, b.col);
  return s.blocked(p.x, p.y, q.x, q.y);
}

TEST_F(StaticSightTest, WallsBoxesPillarsAndTheSphereBlockOpenFloorDoesNot) {
  World w = obstacles_world();
  const maps::GridSpec& g = w.grid();
  const StaticSight sight(w.model(), w.data(), 0.1);
  EXPECT_GT(sight.obstacles(), 4);
  EXPECT_TRUE(blocked(sight, g, {1, 3}, {1, 5})) << "across inner_wall";
  EXPECT_FALSE(blocked(sight, g, {3, 3}, {3, 5})) << "south of inner_wall's end";
  EXPECT_FALSE(blocked(sight, g, {3, 0}, {3, 7})) << "row 3 is open from wall to wall";
  EXPECT_TRUE(blocked(sight, g, {6, 0}, {6, 2})) << "through pillar_a";
  EXPECT_TRUE(blocked(sight, g, {4, 2}, {4, 4})) << "through the ball";
  EXPECT_TRUE(blocked(sight, g, {2, 1}, {2, 3})) << "through box_a";
  EXPECT_FALSE(blocked(sight, g, {0, 0}, {0, 3})) << "along the north row, inside the walls";
  const maps::Point2 in = g.cell_center(0, 0);
  EXPECT_TRUE(sight.blocked(in.x, in.y, in.x, in.y + 1.0)) << "out through wall_north";
  // The robot at (7, 0) is not static geometry: a line through it is clear.
  const maps::Point2 r = g.cell_center(7, 0);
  EXPECT_FALSE(sight.blocked(r.x - 0.2, r.y, r.x + 0.2, r.y));
  // A sight line above every obstacle (walls are 0.3 m high) is clear.
  const StaticSight high(w.model(), w.data(), 0.5);
  EXPECT_FALSE(blocked(high, g, {1, 3}, {1, 5})) << "above the 0.3 m wall";
}

}  // namespace
}  // namespace garcia
