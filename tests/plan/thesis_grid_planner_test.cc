#include "plan/thesis_grid_planner.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <stdexcept>

#include "core/rng.h"

namespace garcia::plan {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kSq = 0.5;
const double kDiag = std::sqrt(2.0) * kSq;

MotionStep pivot(double a) {
  return {BehaviorKind::kPivot, a};
}
MotionStep move(double m) {
  return {BehaviorKind::kMove, m};
}

PlanRequest request(Cell start, Cell target, int rows = 10, int cols = 8,
                    maps::Dir facing = maps::Dir::kN) {
  return PlanRequest{maps::GridSpec{rows, cols, kSq}, start, facing, target};
}

void expect_steps(const std::vector<MotionStep>& got, const std::vector<MotionStep>& want) {
  ASSERT_EQ(got.size(), want.size());
  for (size_t i = 0; i < got.size(); ++i) {
    EXPECT_EQ(got[i].kind, want[i].kind) << "step " << i;
    EXPECT_NEAR(got[i].value, want[i].value, 1e-12) << "step " << i;
  }
}

// Executes a plan on an ideal robot in cell units (x = col, y = -row) and checks what a grid
// path must satisfy: pivots in multiples of 45 degrees, every move ends on a cell centre inside
// the map, and the robot ends on the target facing North.
struct Replay {
  double x, y, yaw;
  int diagonal_moves = 0;
  int straight_moves = 0;
  bool straight_seen = false;
  bool diagonal_after_straight = false;
};
Replay replay(const PlanRequest& r, const Plan& p) {
  Replay s{static_cast<double>(r.start.col), -static_cast<double>(r.start.row), kPi / 2};
  for (const auto& st : p.steps) {
    if (st.kind == BehaviorKind::kPivot) {
      double eighths = st.value / (kPi / 4);
      EXPECT_NEAR(eighths, std::round(eighths), 1e-9) << "pivot not a multiple of 45 degrees";
      s.yaw += st.value;
      continue;
    }
    EXPECT_GT(st.value, 0) << "moves go forward";
    double cells = st.value / kSq;
    s.x += cells * std::cos(s.yaw);
    s.y += cells * std::sin(s.yaw);
    bool diagonal = std::abs(std::abs(std::cos(s.yaw)) - std::abs(std::sin(s.yaw))) < 1e-9;
    if (diagonal) {
      EXPECT_NEAR(st.value, kDiag, 1e-12) << "diagonal moves are one square each";
      ++s.diagonal_moves;
      if (s.straight_seen) s.diagonal_after_straight = true;
    } else {
      ++s.straight_moves;
      s.straight_seen = true;
    }
    EXPECT_NEAR(s.x, std::round(s.x), 1e-9);
    EXPECT_NEAR(s.y, std::round(s.y), 1e-9);
    int col = static_cast<int>(std::lround(s.x));
    int row = static_cast<int>(std::lround(-s.y));
    EXPECT_TRUE(row >= 0 && row < r.grid.rows && col >= 0 && col < r.grid.cols)
        << "left the map at " << row << "," << col;
  }
  return s;
}

TEST(ThesisGridPlanner, SameRowEastIsTheListingsSequence) {
  Plan p = ThesisGridPlanner().plan(request({3, 1}, {3, 5}));
  expect_steps(p.steps, {pivot(-kPi / 2), move(4 * kSq), pivot(kPi / 2)});
  EXPECT_EQ(p.cells.size(), 5u);
  EXPECT_EQ(p.cells.back(), (Cell{3, 5}));
}

TEST(ThesisGridPlanner, SameRowWestIsTheListingsSequence) {
  Plan p = ThesisGridPlanner().plan(request({3, 6}, {3, 2}));
  expect_steps(p.steps, {pivot(kPi / 2), move(4 * kSq), pivot(-kPi / 2)});
}

TEST(ThesisGridPlanner, SameColumnSouthTurnsAroundAndBack) {
  Plan p = ThesisGridPlanner().plan(request({1, 4}, {7, 4}));
  expect_steps(p.steps, {pivot(kPi), move(6 * kSq), pivot(-kPi)});
}

TEST(ThesisGridPlanner, SameColumnNorthJustMoves) {
  Plan p = ThesisGridPlanner().plan(request({8, 2}, {2, 2}));
  expect_steps(p.steps, {move(6 * kSq)});
}

TEST(ThesisGridPlanner, ExactDiagonalSouthEastEndsWithThreeEighthsBack) {
  // The listing: pivot(pi), pivot(+45), n diagonal squares, pivot(3 * 45) to face North.
  Plan p = ThesisGridPlanner().plan(request({1, 1}, {4, 4}));
  expect_steps(p.steps, {pivot(kPi), pivot(kPi / 4), move(kDiag), move(kDiag), move(kDiag),
                         pivot(3 * kPi / 4)});
}

TEST(ThesisGridPlanner, ExactDiagonalNorthWest) {
  Plan p = ThesisGridPlanner().plan(request({5, 5}, {3, 3}));
  expect_steps(p.steps, {pivot(kPi / 4), move(kDiag), move(kDiag), pivot(-kPi / 4)});
}

TEST(ThesisGridPlanner, Figure27ShapeDiagonalThenStraightThenNorth) {
  // Target up and to the right, further up than right: NE diagonal, then straight North.
  Plan p = ThesisGridPlanner().plan(request({8, 1}, {2, 4}));
  expect_steps(p.steps, {pivot(-kPi / 4), move(kDiag), move(kDiag), move(kDiag), pivot(kPi / 4),
                         move(3 * kSq)});
  // Target down and to the left, further left: SW diagonal, then straight West, then North.
  p = ThesisGridPlanner().plan(request({2, 7}, {4, 1}));
  expect_steps(p.steps, {pivot(kPi), pivot(-kPi / 4), move(kDiag), move(kDiag), pivot(-kPi / 4),
                         move(4 * kSq), pivot(-kPi / 2)});
  EXPECT_NEAR(p.end_yaw, kPi / 2, 1e-12);
  std::vector<Cell> want_cells = {{2, 7}, {3, 6}, {4, 5}, {4, 4}, {4, 3}, {4, 2}, {4, 1}};
  EXPECT_EQ(p.cells, want_cells);
}

TEST(ThesisGridPlanner, AlreadyThereDoesNothing) {
  Plan p = ThesisGridPlanner().plan(request({4, 4}, {4, 4}));
  EXPECT_TRUE(p.steps.empty());
  EXPECT_NEAR(p.end_yaw, kPi / 2, 1e-12);
}

TEST(ThesisGridPlanner, NonNorthFacingFirstTurnsNorth) {
  Plan p = ThesisGridPlanner().plan(request({8, 2}, {2, 2}, 10, 8, maps::Dir::kE));
  expect_steps(p.steps, {pivot(kPi / 2), move(6 * kSq)});
  p = ThesisGridPlanner().plan(request({8, 2}, {2, 2}, 10, 8, maps::Dir::kSW));
  expect_steps(p.steps, {pivot(-3 * kPi / 4), move(6 * kSq)});
  // Unknown facing: assumed North, as the listing does.
  p = ThesisGridPlanner().plan(request({8, 2}, {2, 2}, 10, 8, maps::Dir::kUnknown));
  expect_steps(p.steps, {move(6 * kSq)});
}

TEST(ThesisGridPlanner, EveryPairOnSeveralMapsReachesTheTargetInsideTheMap) {
  Rng rng(42);
  for (int trial = 0; trial < 400; ++trial) {
    int rows = static_cast<int>(rng.uniform_int(1, 12));
    int cols = static_cast<int>(rng.uniform_int(1, 12));
    Cell s{static_cast<int>(rng.uniform_int(0, rows - 1)),
                static_cast<int>(rng.uniform_int(0, cols - 1))};
    Cell t{static_cast<int>(rng.uniform_int(0, rows - 1)),
                static_cast<int>(rng.uniform_int(0, cols - 1))};
    PlanRequest r = request(s, t, rows, cols);
    Plan p = ThesisGridPlanner().plan(r);
    Replay end = replay(r, p);
    EXPECT_NEAR(end.x, t.col, 1e-9) << trial;
    EXPECT_NEAR(end.y, -t.row, 1e-9) << trial;
    EXPECT_NEAR(std::remainder(end.yaw - kPi / 2, 2 * kPi), 0, 1e-9) << "ends facing North";
    EXPECT_FALSE(end.diagonal_after_straight) << "diagonal first, then straight";
    EXPECT_LE(end.straight_moves, 1) << "one straight leg at most";
    EXPECT_EQ(end.diagonal_moves, std::min(std::abs(t.row - s.row), std::abs(t.col - s.col)));
    ASSERT_FALSE(p.cells.empty());
    EXPECT_EQ(p.cells.front(), s);
    EXPECT_EQ(p.cells.back(), t);
  }
}

TEST(ThesisGridPlanner, RejectsCellsOffTheMap) {
  EXPECT_THROW(ThesisGridPlanner().plan(request({10, 0}, {0, 0})), std::invalid_argument);
  EXPECT_THROW(ThesisGridPlanner().plan(request({0, 0}, {0, 8})), std::invalid_argument);
  EXPECT_THROW(ThesisGridPlanner().plan(request({0, 0}, {-1, 0})), std::invalid_argument);
  EXPECT_THROW(ThesisGridPlanner().plan(request({0, 0}, {0, 0}, 0, 0)), std::invalid_argument);
}

TEST(PlannerRegistry, NamesAndUnknown) {
  EXPECT_EQ(make_planner("thesis-grid")->name(), "thesis-grid");
  EXPECT_EQ(make_planner("direct")->name(), "direct");
  EXPECT_THROW(make_planner("a-star"), std::invalid_argument);
  EXPECT_EQ(make_planner("thesis-grid-no-final-pivot")->name(), "thesis-grid-no-final-pivot");
  EXPECT_EQ(planner_names(),
            (std::vector<std::string>{"thesis-grid", "direct", "astar", "prioritized",
                                      "thesis-grid-no-final-pivot"}));
  for (const auto& name : planner_names()) EXPECT_EQ(make_planner(name)->name(), name);
}

}  // namespace
}  // namespace garcia::plan
