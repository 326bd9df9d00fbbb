#include "plan/astar_planner.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>

#include "maps/compass.h"
#include "core/rng.h"
#include "map_test_util.h"

namespace garcia::plan {
namespace {

using testing::make_map;
constexpr double kPi = std::numbers::pi;
const double kDiag = std::sqrt(2.0) * 0.5;  // one diagonal step on 0.5 m squares

PlanRequest request(int rows, int cols, Cell s, Cell t, const maps::OccupancyMap* map) {
  PlanRequest r;
  r.grid = maps::GridSpec{rows, cols, 0.5};
  r.start = s;
  r.target = t;
  r.occupancy = map;
  return r;
}

bool blocked(const maps::OccupancyMap& m, const std::vector<Cell>& avoid, Cell c) {
  if (!m.inside(c) || m.blocked(c)) return true;
  for (const auto& a : avoid) {
    if (a == c) return true;
  }
  return false;
}

// Drives the plan step by step, checking every move against the map (on it, free, no corner
// cut, only compass headings), and returns the cells passed.
std::vector<Cell> replay(const Plan& p, const PlanRequest& r, const maps::OccupancyMap& m) {
  double yaw = r.start_yaw ? *r.start_yaw : maps::dir_to_yaw(r.facing);
  Cell at = r.start;
  std::vector<Cell> cells{at};
  for (const MotionStep& s : p.steps) {
    if (s.kind == BehaviorKind::kPivot) {
      yaw += s.value;
      continue;
    }
    EXPECT_EQ(s.kind, BehaviorKind::kMove);
    const double eighths = yaw / (kPi / 4);
    EXPECT_NEAR(eighths, std::round(eighths), 1e-9) << "moves only along compass headings";
    const double dx = std::round(std::cos(yaw)), dy = std::round(std::sin(yaw));
    const int dc = static_cast<int>(dx), dr = static_cast<int>(-dy);
    const double step = (dr != 0 && dc != 0) ? kDiag : 0.5;
    const int n = static_cast<int>(std::lround(s.value / step));
    EXPECT_NEAR(n * step, s.value, 1e-9) << "moves end on cell centres";
    for (int i = 0; i < n; ++i) {
      const Cell to{at.row + dr, at.col + dc};
      EXPECT_FALSE(blocked(m, r.avoid, to)) << "enters a blocked cell " << to.row << "," << to.col;
      if (dr != 0 && dc != 0) {
        EXPECT_FALSE(blocked(m, r.avoid, {to.row, at.col})) << "cuts a corner";
        EXPECT_FALSE(blocked(m, r.avoid, {at.row, to.col})) << "cuts a corner";
      }
      at = to;
      cells.push_back(at);
    }
  }
  EXPECT_NEAR(std::remainder(yaw - p.end_yaw, 2 * kPi), 0, 1e-9) << "end_yaw is where it faces";
  return cells;
}

// The cheapest wheel travel by plain relaxation over (cell, heading), independent of the A*.
double reference_cost(const PlanRequest& r, const maps::OccupancyMap& m) {
  const int rows = r.grid.rows, cols = r.grid.cols;
  const double inf = std::numeric_limits<double>::infinity();
  std::vector<double> cost(static_cast<size_t>(rows * cols * 8), inf);
  const double yaw0 = r.start_yaw ? *r.start_yaw : maps::dir_to_yaw(r.facing);
  auto id = [&](Cell c, int h) { return static_cast<size_t>((c.row * cols + c.col) * 8 + h); };
  for (int h = 0; h < 8; ++h) {
    const double yaw = kPi / 2 - h * kPi / 4;
    cost[id(r.start, h)] = kPivotMetresPerRadian * std::abs(std::remainder(yaw - yaw0, 2 * kPi));
  }
  for (bool changed = true; changed;) {
    changed = false;
    for (int row = 0; row < rows; ++row) {
      for (int col = 0; col < cols; ++col) {
        for (int h = 0; h < 8; ++h) {
          const double c = cost[id({row, col}, h)];
          if (c == inf) continue;
          auto relax = [&](Cell to, int h2, double add) {
            if (c + add < cost[id(to, h2)] - 1e-12) {
              cost[id(to, h2)] = c + add;
              changed = true;
            }
          };
          relax({row, col}, (h + 1) % 8, kPivotMetresPerRadian * kPi / 4);
          relax({row, col}, (h + 7) % 8, kPivotMetresPerRadian * kPi / 4);
          const Cell to{row + maps::kMoveDRow[static_cast<size_t>(h)],
                             col + maps::kMoveDCol[static_cast<size_t>(h)]};
          if (blocked(m, r.avoid, to)) continue;
          if (h % 2 == 1 &&
              (blocked(m, r.avoid, {to.row, col}) || blocked(m, r.avoid, {row, to.col}))) {
            continue;
          }
          relax(to, h, h % 2 == 1 ? kDiag : 0.5);
        }
      }
    }
  }
  double best = inf;
  for (int h = 0; h < 8; ++h) best = std::min(best, cost[id(r.target, h)]);
  return best;
}

TEST(AStarPlanner, DrivesStraightAheadInOneMove) {
  const maps::OccupancyMap m = make_map(10, 8);
  const Plan p = AStarPlanner().plan(request(10, 8, {5, 2}, {1, 2}, &m));
  ASSERT_EQ(p.steps.size(), 1u);
  EXPECT_EQ(p.steps[0], (MotionStep{BehaviorKind::kMove, 2.0}));
  EXPECT_EQ(p.cells, (std::vector<Cell>{{5, 2}, {4, 2}, {3, 2}, {2, 2}, {1, 2}}));
  EXPECT_NEAR(p.end_yaw, kPi / 2, 1e-12);
}

TEST(AStarPlanner, DiagonalFirstThenStraightWithTheLeastTurning) {
  // 3 rows up, 4 columns right: NE x3 then E x1 turns 90 degrees in all; E first would turn 135.
  const maps::OccupancyMap m = make_map(10, 8);
  const Plan p = AStarPlanner().plan(request(10, 8, {5, 2}, {2, 6}, &m));
  ASSERT_EQ(p.steps.size(), 4u);
  EXPECT_EQ(p.steps[0].kind, BehaviorKind::kPivot);
  EXPECT_NEAR(p.steps[0].value, -kPi / 4, 1e-12);
  EXPECT_NEAR(p.steps[1].value, 3 * kDiag, 1e-12);
  EXPECT_NEAR(p.steps[2].value, -kPi / 4, 1e-12);
  EXPECT_NEAR(p.steps[3].value, 0.5, 1e-12);
  EXPECT_NEAR(p.end_yaw, 0, 1e-12) << "ends facing East, no pivot back to North";
  EXPECT_NEAR(path_cost_m(p), 3 * kDiag + 0.5 + kPivotMetresPerRadian * kPi / 2, 1e-12);
}

TEST(AStarPlanner, NeverCutsAnObstaclesCorner) {
  // NE from (2,1) to (1,2) would brush past box_a at (1,1): the robot goes E then N instead.
  const maps::OccupancyMap m = make_map(4, 4, {{{1, 1}, "box_a"}});
  PlanRequest r = request(4, 4, {2, 1}, {1, 2}, &m);
  r.facing = maps::Dir::kE;
  const Plan p = AStarPlanner().plan(r);
  EXPECT_EQ(p.cells, (std::vector<Cell>{{2, 1}, {2, 2}, {1, 2}}));
  EXPECT_EQ(replay(p, r, m), p.cells);
}

TEST(AStarPlanner, RespectsBlockedMovesAndAvoidedCells) {
  maps::OccupancyMap m = make_map(3, 3);
  m.moves[static_cast<size_t>((0 * 3 + 0) * maps::kCompassMoves + 2)] = 1;  // (0,0) -> E blocked
  PlanRequest r = request(3, 3, {0, 0}, {0, 2}, &m);
  r.facing = maps::Dir::kE;
  r.avoid = {{1, 1}};
  const Plan p = AStarPlanner().plan(r);
  ASSERT_TRUE(p.reachable);
  ASSERT_GE(p.cells.size(), 2u);
  EXPECT_NE(p.cells[1], (Cell{0, 1})) << "the blocked move is not taken";
  for (const auto& c : p.cells)
    EXPECT_NE(c, (Cell{1, 1})) << "the avoided cell is not entered";
  EXPECT_EQ(replay(p, r, m), p.cells);
  EXPECT_EQ(p.cells.back(), (Cell{0, 2}));
}

TEST(AStarPlanner, FirstPivotStartsFromTheRealHeading) {
  const maps::OccupancyMap m = make_map(10, 8);
  PlanRequest r = request(10, 8, {5, 2}, {1, 2}, &m);
  r.facing = maps::Dir::kE;  // overridden by the real yaw
  r.start_yaw = kPi / 2 + 0.1;
  const Plan p = AStarPlanner().plan(r);
  ASSERT_EQ(p.steps.size(), 2u);
  EXPECT_EQ(p.steps[0].kind, BehaviorKind::kPivot);
  EXPECT_NEAR(p.steps[0].value, -0.1, 1e-12);
  EXPECT_NEAR(p.steps[1].value, 2.0, 1e-12);
  // Across the +-pi seam: from yaw -pi + 0.05 (just past West) to West is -0.05.
  r.target = {5, 0};
  r.start_yaw = -kPi + 0.05;
  const Plan w = AStarPlanner().plan(r);
  ASSERT_EQ(w.steps.size(), 2u);
  EXPECT_NEAR(w.steps[0].value, -0.05, 1e-12);
  EXPECT_NEAR(std::abs(w.end_yaw), kPi, 1e-12);
}

TEST(AStarPlanner, AlreadyThereDoesNothingAtAll) {
  const maps::OccupancyMap m = make_map(10, 8);
  PlanRequest r = request(10, 8, {3, 3}, {3, 3}, &m);
  r.start_yaw = 0.3;  // between compass points: still no pivot
  const Plan p = AStarPlanner().plan(r);
  EXPECT_TRUE(p.reachable);
  EXPECT_TRUE(p.steps.empty());
  EXPECT_EQ(p.cells, (std::vector<Cell>{{3, 3}}));
  EXPECT_NEAR(p.end_yaw, 0.3, 1e-12);
}

TEST(AStarPlanner, BlockedTargetIsUnreachableWithItsBlocker) {
  const maps::OccupancyMap m = make_map(8, 8, {{{5, 6}, "box_b"}});
  const Plan p = AStarPlanner().plan(request(8, 8, {1, 1}, {5, 6}, &m));
  EXPECT_FALSE(p.reachable);
  EXPECT_TRUE(p.steps.empty());
  EXPECT_EQ(p.why, "no path from (1, 1) to (5, 6): target cell is blocked by 'box_b'");
}

TEST(AStarPlanner, EnclosedTargetIsUnreachable) {
  std::vector<std::pair<Cell, std::string>> ring;
  for (int r = 3; r <= 5; ++r) {
    for (int c = 3; c <= 5; ++c) {
      if (r != 4 || c != 4) ring.push_back({{r, c}, "wall"});
    }
  }
  const maps::OccupancyMap m = make_map(8, 8, ring);
  const Plan p = AStarPlanner().plan(request(8, 8, {0, 0}, {4, 4}, &m));
  EXPECT_FALSE(p.reachable);
  EXPECT_TRUE(p.steps.empty());
  EXPECT_EQ(p.why, "no path from (0, 0) to (4, 4): every route is blocked");
  // A target seen occupied is unreachable too, and says so.
  PlanRequest r = request(8, 8, {0, 0}, {7, 7}, &m);
  r.avoid = {{7, 7}};
  EXPECT_EQ(AStarPlanner().plan(r).why,
            "no path from (0, 0) to (7, 7): target cell is avoided (seen occupied)");
}

TEST(AStarPlanner, CheapestOnRandomMaps) {
  Rng rng(11);
  for (int trial = 0; trial < 60; ++trial) {
    std::vector<std::pair<Cell, std::string>> boxes;
    for (int i = 0; i < 25; ++i) {
      boxes.push_back(
          {{static_cast<int>(rng.uniform_int(0, 9)), static_cast<int>(rng.uniform_int(0, 9))},
           "box"});
    }
    const maps::OccupancyMap m = make_map(10, 10, boxes);
    Cell s{static_cast<int>(rng.uniform_int(0, 9)), static_cast<int>(rng.uniform_int(0, 9))};
    Cell t{static_cast<int>(rng.uniform_int(0, 9)), static_cast<int>(rng.uniform_int(0, 9))};
    PlanRequest r = request(10, 10, s, t, &m);
    r.start_yaw = rng.uniform(-kPi, kPi);
    if (trial % 3 == 0)
      r.avoid = {
          {static_cast<int>(rng.uniform_int(0, 9)), static_cast<int>(rng.uniform_int(0, 9))}};
    const Plan p = AStarPlanner().plan(r);
    const double ref = reference_cost(r, m);
    if (s == t) continue;
    if (!std::isfinite(ref) || blocked(m, r.avoid, t)) {
      EXPECT_FALSE(p.reachable) << "trial " << trial;
      continue;
    }
    ASSERT_TRUE(p.reachable) << "trial " << trial << ": " << p.why;
    EXPECT_NEAR(path_cost_m(p), ref, 1e-9) << "trial " << trial;
    EXPECT_EQ(replay(p, r, m), p.cells) << "trial " << trial;
    EXPECT_EQ(p.cells.back(), t);
    for (size_t i = 1; i < p.steps.size(); ++i) {
      EXPECT_NE(p.steps[i].kind, p.steps[i - 1].kind) << "runs and turns are merged";
    }
  }
}

TEST(AStarPlanner, HundredByHundredThroughTheOnlyGap) {
  // A wall down column 50 except its last row: the robot must cross at (99, 50), straight
  // through (a diagonal into or out of the gap would cut the wall's corner).
  std::vector<std::pair<Cell, std::string>> wall;
  for (int r = 0; r < 99; ++r) wall.push_back({{r, 50}, "wall"});
  const maps::OccupancyMap m = make_map(100, 100, wall);
  const PlanRequest r = request(100, 100, {0, 0}, {0, 99}, &m);
  const Plan p = AStarPlanner().plan(r);
  ASSERT_TRUE(p.reachable) << p.why;
  const auto at = std::find(p.cells.begin(), p.cells.end(), Cell{99, 50});
  ASSERT_NE(at, p.cells.end());
  EXPECT_EQ(*(at - 1), (Cell{99, 49}));
  EXPECT_EQ(*(at + 1), (Cell{99, 51}));
  EXPECT_EQ(replay(p, r, m), p.cells);
  // 97 diagonals, 103 straight squares, and a full turn in all (N -> S side -> E -> N side).
  EXPECT_NEAR(path_cost_m(p), 97 * kDiag + 103 * 0.5 + kPivotMetresPerRadian * 2 * kPi, 1e-9);
}

TEST(AStarPlanner, RegistryAndFlags) {
  auto p = make_planner("astar");
  EXPECT_EQ(p->name(), "astar");
  EXPECT_TRUE(p->uses_map());
  EXPECT_FALSE(p->plans_team());
  // Without a map everything is free.
  const Plan q = p->plan(request(10, 8, {9, 0}, {0, 7}, nullptr));
  EXPECT_TRUE(q.reachable);
  EXPECT_EQ(q.cells.back(), (Cell{0, 7}));
  EXPECT_THROW(p->plan(request(10, 8, {10, 0}, {0, 0}, nullptr)), std::invalid_argument);
}

}  // namespace
}  // namespace garcia::plan
