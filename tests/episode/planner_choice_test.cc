// Tests of src/episode/planner_choice.*: what "auto" (or an omitted planner) stands for, on
// hand-made maps and on the shipped arenas' occupancy maps; named planners pass through.
#include "episode/planner_choice.h"

#include <gtest/gtest.h>

#include "episode/arena_occupancy.h"
#include "physics/scene_builder.h"
#include "test_support.h"

namespace garcia::episode {
namespace {

class PlannerChoiceTest : public testing::NoMujocoWarnings {};

maps::OccupancyMap open_map(int rows, int cols) {
  maps::OccupancyMap m;
  m.rows = rows;
  m.cols = cols;
  m.cells.assign(static_cast<size_t>(rows * cols), 0);
  m.moves.assign(static_cast<size_t>(rows * cols * maps::kCompassMoves), 0);
  m.why.assign(static_cast<size_t>(rows * cols), "");
  return m;
}

TEST_F(PlannerChoiceTest, AutoPicksByWhetherTheMapBlocksACell) {
  maps::OccupancyMap m = open_map(3, 4);
  EXPECT_EQ(choose_planner("auto", m, 3), "thesis-grid");
  EXPECT_EQ(choose_planner("", m, 3), "thesis-grid");
  EXPECT_EQ(choose_planner("auto", maps::OccupancyMap{}, 3), "thesis-grid");  // no map at all
  // A blocked move alone (a thin wall) is not a blocked cell: the thesis's paths still fit.
  m.moves[0] = 1;
  EXPECT_EQ(choose_planner("auto", m, 3), "thesis-grid");
  m.cells[5] = 1;
  EXPECT_EQ(choose_planner("auto", m, 3), "astar");
  EXPECT_EQ(choose_planner("", m, 3), "astar");
}

TEST_F(PlannerChoiceTest, AutoReservesPathsForABigTeamOnAnyMap) {
  maps::OccupancyMap m = open_map(40, 40);
  EXPECT_EQ(choose_planner("auto", m, kCrowdRobots - 1), "thesis-grid");
  EXPECT_EQ(choose_planner("auto", m, kCrowdRobots), "prioritized");
  EXPECT_EQ(choose_planner("", m, 100), "prioritized");
  m.cells[5] = 1;
  EXPECT_EQ(choose_planner("auto", m, 100), "prioritized");
  EXPECT_EQ(choose_planner("auto", m, 0), "astar");  // a standalone robot: the map decides
  EXPECT_EQ(choose_planner("astar", m, 100), "astar");
  EXPECT_NE(planner_choice_reason("auto", m, 100).find("100 robots"), std::string::npos);
  EXPECT_EQ(planner_choice_reason("thesis-grid", m, 100), "");
}

TEST_F(PlannerChoiceTest, ANamedPlannerIsKept) {
  maps::OccupancyMap m = open_map(2, 2);
  m.cells[0] = 1;
  EXPECT_EQ(choose_planner("thesis-grid", m, 3), "thesis-grid");
  EXPECT_EQ(choose_planner("direct", m, 3), "direct");
  EXPECT_EQ(choose_planner("direct", open_map(2, 2), 3), "direct");
}

TEST_F(PlannerChoiceTest, OnTheShippedArenas) {
  const std::string models = default_models_dir();
  EXPECT_EQ(choose_planner("auto", *arena_occupancy("thesis-10x8", models), 3), "thesis-grid");
  EXPECT_EQ(choose_planner("auto", *arena_occupancy("tabletop", models), 3), "thesis-grid");
  EXPECT_EQ(choose_planner("auto", *arena_occupancy("open-40x40", models), 3), "thesis-grid");
  EXPECT_EQ(choose_planner("auto", *arena_occupancy("open-7x9", models), 3), "thesis-grid");
  EXPECT_EQ(choose_planner("auto", *arena_occupancy("obstacles", models), 3), "astar");
}

}  // namespace
}  // namespace garcia::episode
