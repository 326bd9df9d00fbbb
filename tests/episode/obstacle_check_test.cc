// Tests of src/episode/obstacle_check.*: a robot or target in a cell an obstacle covers is
// refused, naming the field, the cell and the geom; random placement keeps out of such cells.
// No sockets.
#include "episode/obstacle_check.h"

#include <gtest/gtest.h>

#include <stdexcept>
#include <string>

#include "episode/catalog.h"
#include "episode/default_scenario.h"
#include "episode/overrides.h"
#include "episode/scenario_json.h"
#include "test_support.h"

namespace garcia::episode {
namespace {

class ObstacleCheckTest : public testing::NoMujocoWarnings {};

// Robots at (7, 0) and (7, 7), targets at (0, 0) and (3, 7) of the obstacles arena: all free.
Scenario obstacles_scenario() {
  Scenario s;
  s.arena = "obstacles";
  s.robots = {{{7, 0}, "N"}, {{7, 7}, "N"}};
  s.targets = {{0, 0}, {3, 7}};
  return s;
}

std::string error_of(const Scenario& s) {
  try {
    check_obstacles(s, GARCIA_MODELS_DIR);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

TEST_F(ObstacleCheckTest, AcceptsFreeCells) {
  EXPECT_EQ(error_of(obstacles_scenario()), "");
  Scenario d = default_scenario();  // the thesis map has walls only
  EXPECT_EQ(error_of(d), "");
}

TEST_F(ObstacleCheckTest, RefusesARobotStartingInsideAnObstacle) {
  Scenario s = obstacles_scenario();
  s.robots[1].cell = {1, 4};  // the inner wall
  EXPECT_EQ(error_of(s),
            "scenario: robots[1]: cell (1, 4) is covered by obstacle 'inner_wall' of arena "
            "obstacles (the robot would start inside it facing N)");
}

TEST_F(ObstacleCheckTest, RefusesATargetNoRobotCouldStandOn) {
  Scenario s = obstacles_scenario();
  s.targets[0] = {2, 2};  // box_a
  EXPECT_EQ(error_of(s),
            "scenario: targets[0]: cell (2, 2) is covered by obstacle 'box_a' of arena "
            "obstacles (a robot there would overlap it facing N, E, S and W)");
}

TEST_F(ObstacleCheckTest, TheHeadingDecidesForAPartlyCoveredCell) {
  // box_b reaches into (4, 5): a robot facing North overlaps it, one facing East does not, so
  // the cell is a usable target, and a start facing East, but not a start facing North.
  Scenario s = obstacles_scenario();
  s.targets[1] = {4, 5};
  EXPECT_EQ(error_of(s), "");
  s.robots[0] = {{4, 5}, "E"};
  s.targets[1] = {3, 7};
  EXPECT_EQ(error_of(s), "");
  s.robots[0].facing = "N";
  EXPECT_NE(error_of(s).find("robots[0]: cell (4, 5) is covered by obstacle 'box_b'"),
            std::string::npos)
      << error_of(s);
}

TEST_F(ObstacleCheckTest, CheckAgainstTheBuiltinCatalogRunsIt) {
  const Catalog catalog = builtin_catalog(GARCIA_MODELS_DIR);
  Scenario s = obstacles_scenario();
  check_against(s, catalog);  // free: no throw
  s.robots[0].cell = {6, 1};  // pillar_a
  EXPECT_THROW(check_against(s, catalog), std::invalid_argument);
  // A hand-built catalog has no models: obstacles are not checked.
  Catalog hand = catalog;
  hand.models_dir.clear();
  EXPECT_NO_THROW(check_against(s, hand));
}

TEST_F(ObstacleCheckTest, RandomPlacementKeepsOutOfCoveredCells) {
  const Catalog catalog = builtin_catalog(GARCIA_MODELS_DIR);
  for (std::uint64_t seed = 1; seed <= 40; ++seed) {
    ScenarioOverrides o;
    o.arena = "obstacles";
    o.seed = seed;
    o.robots = 8;
    o.targets = 8;
    const Scenario s = apply_overrides(default_scenario(), o, catalog);  // checks them too
    for (const RobotSpec& r : s.robots) {
      EXPECT_TRUE(start_covered_by(s.arena, GARCIA_MODELS_DIR, r.cell, r.facing).empty())
          << "seed " << seed << " robot at (" << r.cell.row << ", " << r.cell.col << ")";
    }
    for (const Cell& t : s.targets) {
      EXPECT_TRUE(target_covered_by(s.arena, GARCIA_MODELS_DIR, t).empty())
          << "seed " << seed << " target at (" << t.row << ", " << t.col << ")";
    }
  }
}

TEST_F(ObstacleCheckTest, CoveredCellsDoNotCountAsFree) {
  // 64 cells less the 4 targets of the default scenario leave 60; the obstacles cover more
  // than 2 of those, so 58 robots do not fit (they would without the obstacles).
  ScenarioOverrides o;
  o.arena = "obstacles";
  o.robots = 58;
  o.targets = 1;
  try {
    apply_overrides(default_scenario(), o, builtin_catalog(GARCIA_MODELS_DIR));
    FAIL() << "58 robots placed among the free cells of the obstacles arena";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("--robots: cannot place 58"), std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace garcia::episode
