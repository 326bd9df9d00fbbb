#include "physics/scene_builder.h"

#include <filesystem>
#include <fstream>
#include <string>

#include "physics_test_support.h"

namespace garcia {
namespace {

class SceneBuilderTest : public testing::PhysicsTest {
 protected:
  // Writes `text` to a temporary arena file and returns its path.
  std::string write_arena(const std::string& name, const std::string& text) {
    const auto dir = std::filesystem::path(GARCIA_BINARY_DIR) / "physics_test_arenas";
    std::filesystem::create_directories(dir);
    const auto path = dir / name;
    std::ofstream(path) << text;
    return path.string();
  }
  SceneSpec spec(const std::string& arena, std::vector<RobotPlacement> robots = {}) {
    SceneSpec s;
    s.arena = arena;
    s.models_dir = GARCIA_MODELS_DIR;
    s.robots = std::move(robots);
    return s;
  }
  static RobotPlacement cell(int r, int c, std::string name = "") {
    RobotPlacement p;
    p.name = std::move(name);
    p.cell = {r, c};
    return p;
  }
  // The message of the exception build_scene(s) throws ("" if none).
  static std::string error_of(const SceneSpec& s) {
    try {
      build_scene(s);
    } catch (const std::exception& e) {
      return e.what();
    }
    return "";
  }
};

TEST_F(SceneBuilderTest, EveryArenaCompilesWithRobotsAndDeclaresItsGrid) {
  for (const char* arena : {"thesis-10x8", "tabletop", "obstacles", "open-40x40"}) {
    Scene s = build_scene(spec(arena, {cell(0, 0), cell(1, 1), cell(2, 3)}));
    ASSERT_TRUE(s.model) << arena;
    EXPECT_EQ(s.robots.size(), 3u);
    EXPECT_EQ(s.robots[1].name, "r1");
    EXPECT_EQ(s.arena_name, arena);
    EXPECT_EQ(mj_name2id(s.model.get(), mjOBJ_BODY, "r2/garcia"), s.robots[2].body);
    EXPECT_GE(s.model->nconmax, 3 * 3);
  }
  const Scene t = build_scene(spec("thesis-10x8"));
  EXPECT_EQ(t.grid.rows, 10);
  EXPECT_EQ(t.grid.cols, 8);
  EXPECT_DOUBLE_EQ(t.grid.square, 0.5);
  const Scene tab = build_scene(spec("tabletop"));
  EXPECT_DOUBLE_EQ(tab.grid.surface_z, 0.75);
}

TEST_F(SceneBuilderTest, RobotStartsAtCellCentreWithHeading) {
  RobotPlacement p = cell(9, 0);
  p.yaw = maps::kYawEast;
  World w(build_scene(spec("thesis-10x8", {p})));
  const maps::Point2 c = w.grid().cell_center(9, 0);
  EXPECT_NEAR(w.true_pose(0).x, c.x, 1e-9);
  EXPECT_NEAR(w.true_pose(0).y, c.y, 1e-9);
  EXPECT_NEAR(w.true_pose(0).yaw, maps::kYawEast, 1e-9);
  EXPECT_NEAR(c.x, -1.75, 1e-12);  // west column
  EXPECT_NEAR(c.y, -2.25, 1e-12);  // south row
}

TEST_F(SceneBuilderTest, ConstraintBudgetGrowsWithRobots) {
  std::vector<RobotPlacement> many;
  for (int i = 0; i < 40; ++i) many.push_back(cell(i / 8, i % 8));
  const Scene a = build_scene(spec("thesis-10x8", {cell(0, 0)}));
  const Scene b = build_scene(spec("thesis-10x8", many));
  EXPECT_GT(b.model->nconmax, a.model->nconmax + 39 * 3);
  EXPECT_GT(b.model->njmax, a.model->njmax + 39 * 7);
}

TEST_F(SceneBuilderTest, MissingArenaNamesTheFileAndTheKnownArenas) {
  const std::string e = error_of(spec("no-such-arena"));
  EXPECT_NE(e.find("unknown arena 'no-such-arena'"), std::string::npos) << e;
  EXPECT_NE(e.find("thesis-10x8"), std::string::npos) << e;
  const std::string f = error_of(spec("/nonexistent/dir/arena.xml"));
  EXPECT_NE(f.find("does not exist"), std::string::npos) << f;
}

TEST_F(SceneBuilderTest, InvalidXmlIsReported) {
  const std::string e = error_of(spec(write_arena("broken.xml", "<mujoco><worldbody>")));
  EXPECT_NE(e.find("is not valid XML"), std::string::npos) << e;
  const std::string g = error_of(spec(write_arena("notmjcf.xml", "<robot/>")));
  EXPECT_NE(g.find("root element must be <mujoco>"), std::string::npos) << g;
}

TEST_F(SceneBuilderTest, ArenaWithoutGridIsReported) {
  const std::string e = error_of(spec(write_arena(
      "nogrid.xml", "<mujoco><worldbody><geom type='plane' size='1 1 1'/></worldbody></mujoco>")));
  EXPECT_NE(e.find("declares no grid"), std::string::npos) << e;
  const std::string g = error_of(spec(write_arena(
      "badgrid.xml",
      "<mujoco><custom><numeric name='garcia_grid' data='10 0 0.5 0 0'/></custom></mujoco>")));
  EXPECT_NE(g.find("rows and cols"), std::string::npos) << g;
}

TEST_F(SceneBuilderTest, ArenaThatMujocoRejectsIsReported) {
  const std::string e = error_of(
      spec(write_arena("badgeom.xml",
                       "<mujoco><custom><numeric name='garcia_grid' data='2 2 0.5 0 1'/></custom>"
                       "<worldbody><geom type='nosuchtype' size='1'/></worldbody></mujoco>")));
  EXPECT_NE(e.find("does not compile in MuJoCo"), std::string::npos) << e;
  EXPECT_NE(e.find("nosuchtype"), std::string::npos) << e;
}

TEST_F(SceneBuilderTest, RobotOutsideTheMapIsReported) {
  const std::string e = error_of(spec("thesis-10x8", {cell(10, 0, "r7")}));
  EXPECT_NE(e.find("robot r7 at cell (10, 0) is outside the map"), std::string::npos) << e;
  EXPECT_NE(e.find("rows 0..9"), std::string::npos) << e;
  const std::string f = error_of(spec("thesis-10x8", {testing::at(5.0, 0, 0)}));
  EXPECT_NE(f.find("is outside the map"), std::string::npos) << f;
}

TEST_F(SceneBuilderTest, TwoRobotsInOneCellAreReported) {
  const std::string e = error_of(spec("thesis-10x8", {cell(3, 3), cell(1, 1), cell(3, 3)}));
  EXPECT_NE(e.find("robots r0 and r2 are both placed in cell (3, 3)"), std::string::npos) << e;
}

TEST_F(SceneBuilderTest, DuplicateOrBadNamesAreReported) {
  EXPECT_NE(error_of(spec("thesis-10x8", {cell(0, 0, "a"), cell(0, 1, "a")})).find("named 'a'"),
            std::string::npos);
  EXPECT_NE(error_of(spec("thesis-10x8", {cell(0, 0, "a/b")})).find("may not contain"),
            std::string::npos);
}

}  // namespace
}  // namespace garcia
