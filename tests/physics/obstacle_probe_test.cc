// Tests of src/physics/obstacle_probe.*: which static geoms a robot's chassis overlaps at a pose,
// on the shipped obstacles arena and on a small arena written here (an unnamed geom).
#include "physics/obstacle_probe.h"

#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "physics_test_support.h"

namespace garcia {
namespace {

class ObstacleProbeTest : public testing::PhysicsTest {};

// The obstacles arena with one robot at cell (7, 0), its south-west corner (free).
Scene obstacles_scene() {
  SceneSpec spec;
  spec.arena = "obstacles";
  spec.models_dir = GARCIA_MODELS_DIR;
  RobotPlacement p;
  p.cell = {7, 0};
  spec.robots.push_back(p);
  return build_scene(spec);
}

std::vector<std::string> labels_at(ObstacleProbe& probe, const maps::GridSpec& g, Cell c, double yaw) {
  std::vector<std::string> out;
  const maps::Point2 p = g.cell_center(c.row, c.col);
  for (const int geom : probe.overlapping({p.x, p.y, yaw})) out.push_back(probe.label(geom));
  return out;
}

TEST_F(ObstacleProbeTest, NamesTheObstacleUnderACell) {
  const Scene scene = obstacles_scene();
  ObstacleProbe probe(scene, 0);
  const maps::GridSpec& g = scene.grid;
  // The inner wall runs North-South through the centres of (0, 4) .. (2, 4).
  EXPECT_EQ(labels_at(probe, g, {1, 4}, maps::kYawNorth), std::vector<std::string>{"inner_wall"});
  EXPECT_EQ(labels_at(probe, g, {1, 4}, maps::kYawEast), std::vector<std::string>{"inner_wall"});
  // box_a covers (2, 2) whole.
  EXPECT_EQ(labels_at(probe, g, {2, 2}, maps::kYawWest), std::vector<std::string>{"box_a"});
  // Free cells, and the floor is not an obstacle.
  EXPECT_TRUE(labels_at(probe, g, {7, 0}, maps::kYawNorth).empty());
  EXPECT_TRUE(labels_at(probe, g, {3, 7}, maps::kYawSouth).empty());
  // Next to the arena wall: (0, 0) facing North keeps its nose clear of wall_north.
  EXPECT_TRUE(labels_at(probe, g, {0, 0}, maps::kYawNorth).empty());
}

TEST_F(ObstacleProbeTest, DependsOnTheHeadingWhereAnObstacleCoversPartOfACell) {
  const Scene scene = obstacles_scene();
  ObstacleProbe probe(scene, 0);
  // box_b (y -0.6 .. -0.4) reaches 0.15 m into cell (4, 5) (centre y -0.25): facing North the
  // chassis's tail (0.165 m behind the axle) overlaps it; facing East its half width does not.
  EXPECT_EQ(labels_at(probe, scene.grid, {4, 5}, maps::kYawNorth), std::vector<std::string>{"box_b"});
  EXPECT_TRUE(labels_at(probe, scene.grid, {4, 5}, maps::kYawEast).empty());
}

TEST_F(ObstacleProbeTest, LabelsAnUnnamedGeomByItsNumberAndBody) {
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / ("garcia-probe-" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const std::string arena = (dir / "unnamed.xml").string();
  std::ofstream(arena) << R"(<mujoco model="unnamed">
  <custom><numeric name="garcia_grid" data="2 2 0.5 -0.5 0.5 0"/></custom>
  <worldbody>
    <geom name="floor" type="plane" size="2 2 0.1" contype="1" conaffinity="3"/>
    <body name="crate" pos="0.25 0.25 0.1"><geom type="box" size="0.1 0.1 0.1"/></body>
  </worldbody>
</mujoco>)";
  SceneSpec spec;
  spec.arena = arena;
  spec.models_dir = GARCIA_MODELS_DIR;
  RobotPlacement p;
  p.cell = {1, 0};
  spec.robots.push_back(p);
  const Scene scene = build_scene(spec);
  ObstacleProbe probe(scene, 0);
  const std::vector<std::string> at_crate = labels_at(probe, scene.grid, {0, 1}, maps::kYawNorth);
  ASSERT_EQ(at_crate.size(), 1u);
  EXPECT_EQ(at_crate[0].rfind("geom #", 0), 0u) << at_crate[0];
  EXPECT_NE(at_crate[0].find(" of body crate"), std::string::npos) << at_crate[0];
  EXPECT_TRUE(labels_at(probe, scene.grid, {1, 0}, maps::kYawNorth).empty());
  std::filesystem::remove_all(dir);
}

TEST_F(ObstacleProbeTest, RefusesARobotTheSceneDoesNotHave) {
  const Scene scene = obstacles_scene();
  EXPECT_THROW(ObstacleProbe(scene, 1), std::invalid_argument);
  EXPECT_THROW(ObstacleProbe(scene, -1), std::invalid_argument);
}

}  // namespace
}  // namespace garcia
