// Tests of src/episode/assignment_cost.*: the matrix result.json's cost and optimal are taken
// on (euclidean: cell-centre distances; path: the scenario planner's path costs, pivots
// included), and a case where path costs change the optimal assignment.
#include "episode/assignment_cost.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "plan/planner.h"
#include "agents/pref_costs.h"

namespace garcia::episode {
namespace {

constexpr double kPivot = plan::kPivotMetresPerRadian;
constexpr double kPi = std::numbers::pi;

// Two robots facing away from the targets they are nearest to: r0 at (2, 0) facing South,
// r1 at (2, 3) facing North; t0 at (0, 1), t1 at (5, 1), on the thesis's 10 x 8 map.
Scenario facing_away(const std::string& costs) {
  Scenario s;
  s.robots = {{{2, 0}, "S"}, {{2, 3}, "N"}};
  s.targets = {{0, 1}, {5, 1}};
  s.planner = "direct";
  s.allocator.costs = costs;
  return s;
}

const maps::GridSpec kGrid{10, 8, 0.5, -2.0, 2.5};

TEST(AssignmentCost, EuclideanIsTheCellCentreDistance) {
  const Scenario s = facing_away("euclidean");
  const auto m = cost_matrix_m(s, kGrid, nullptr);
  EXPECT_EQ(m, distance_matrix_m(s, kGrid));
  EXPECT_NEAR(m[0][0], std::hypot(2, 1) * 0.5, 1e-12);
  EXPECT_NEAR(m[1][1], std::hypot(3, 2) * 0.5, 1e-12);
}

TEST(AssignmentCost, PathCostsAreTheScenarioPlannersWithPivots) {
  Scenario s = facing_away("path");
  const auto m = cost_matrix_m(s, kGrid, nullptr);
  ASSERT_EQ(m.size(), 2u);
  // direct: turn toward the target, drive. r0 faces South; t0 is at bearing atan2(2, 1).
  const double to_t0 = std::atan2(2.0, 1.0);
  EXPECT_NEAR(m[0][0], std::hypot(2, 1) * 0.5 + kPivot * (kPi / 2 + to_t0), 1e-9);
  EXPECT_NEAR(m[0][1], std::hypot(3, 1) * 0.5 + kPivot * (kPi / 2 - std::atan2(3.0, 1.0)), 1e-9);
  // thesis-grid: the same matrix as each robot's own PREF values, pivots included.
  s.planner = "thesis-grid";
  const auto g = cost_matrix_m(s, kGrid, nullptr);
  const auto planner = plan::make_planner("thesis-grid");
  for (std::size_t i = 0; i < s.robots.size(); ++i) {
    plan::PlanRequest from;
    from.grid = maps::GridSpec{10, 8, 0.5};
    from.start = s.robots[i].cell;
    from.facing = *net::parse_dir(s.robots[i].facing);
    EXPECT_EQ(g[i], agents::own_costs("path", *planner, from, s.targets)) << i;
    for (std::size_t j = 0; j < s.targets.size(); ++j) {
      EXPECT_GT(g[i][j], distance_matrix_m(s, kGrid)[i][j]) << i << "," << j;
    }
  }
}

TEST(AssignmentCost, PathCostsChangeTheOptimalAssignment) {
  // Straight lines: r0 -> t0, r1 -> t1 (2.92 m against 3.00 m). With the turns each robot
  // must make first, the other way round is cheaper (3.09 m against 3.39 m).
  const std::vector<TargetChoice> near_first = {0, 1}, crossed = {1, 0};
  const CostOut e = assignment_cost(facing_away("euclidean"), kGrid, near_first);
  EXPECT_NEAR(e.chosen_m, 2.921, 1e-3);
  EXPECT_NEAR(e.optimal_m, e.chosen_m, 1e-9);
  const CostOut p = assignment_cost(facing_away("path"), kGrid, crossed);
  EXPECT_NEAR(p.chosen_m, 3.094, 1e-3);
  EXPECT_NEAR(p.optimal_m, p.chosen_m, 1e-9);
  const CostOut q = assignment_cost(facing_away("path"), kGrid, near_first);
  EXPECT_NEAR(q.chosen_m, 3.386, 1e-3);
  EXPECT_NEAR(q.gap_m, q.chosen_m - p.optimal_m, 1e-9);
  EXPECT_GT(q.gap_m, 0.25);
}

TEST(AssignmentCost, AutoIsChosenOnTheMapAndUnknownPlannersAreRefused) {
  Scenario s = facing_away("path");
  s.planner = "auto";  // no blocked cell: thesis-grid
  Scenario g = s;
  g.planner = "thesis-grid";
  EXPECT_EQ(cost_matrix_m(s, kGrid, nullptr), cost_matrix_m(g, kGrid, nullptr));
  s.planner = "no-such-planner";
  EXPECT_THROW(cost_matrix_m(s, kGrid, nullptr), std::invalid_argument);
}

}  // namespace
}  // namespace garcia::episode
