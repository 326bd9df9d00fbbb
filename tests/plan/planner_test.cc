// Tests of src/plan/planner.*: the registry (`arena list planners`) and what every
// built-in does with the robot's heading. Only thesis-grid keeps the thesis's North convention
// (face North first, pivot back to North at the end); every other planner, and
// thesis-grid-no-final-pivot, starts from the robot's facing and ends facing its last leg.
#include "plan/planner.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "maps/compass.h"
#include "plan/thesis_grid_planner.h"
#include "core/rng.h"

namespace garcia::plan {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kSq = 0.5;

// The end of a plan played on an ideal robot from `yaw0` (world yaw): position in cells
// (x = col, y = -row), the heading, and the heading of the last move.
struct End {
  double x = 0, y = 0, yaw = 0, last_move_yaw = 0;
  int pivots = 0;
};
End play(const PlanRequest& r, const Plan& p, double yaw0) {
  End e{static_cast<double>(r.start.col), -static_cast<double>(r.start.row), yaw0, yaw0};
  for (const MotionStep& s : p.steps) {
    if (s.kind == BehaviorKind::kPivot) {
      e.yaw += s.value;
      ++e.pivots;
    } else if (s.kind == BehaviorKind::kMove) {
      e.x += s.value / kSq * std::cos(e.yaw);
      e.y += s.value / kSq * std::sin(e.yaw);
      e.last_move_yaw = e.yaw;
    }
  }
  return e;
}

PlanRequest request(Cell start, maps::Dir facing, Cell target) {
  PlanRequest r;
  r.grid = maps::GridSpec{10, 8, kSq};
  r.start = start;
  r.facing = facing;
  r.target = target;
  return r;
}

double yaw_diff(double a, double b) {
  return std::remainder(a - b, 2 * kPi);
}

// One robot's plan from `start` facing `facing` to `target` on an empty 10 x 8 map; the
// prioritized planner plans a team of one.
Plan plan_with(const Planner& p, Cell start, maps::Dir facing, Cell target) {
  const PlanRequest r = request(start, facing, target);
  if (!p.plans_team()) return p.plan(r);
  TeamPlanRequest t;
  t.grid = r.grid;
  t.targets = {target};
  TeamMember m;
  m.address = "127.0.0.10";
  m.start = start;
  m.facing = facing;
  m.target = 0;
  t.members = {m};
  return p.plan_team(t).at(0);
}

TEST(PlannerRegistry, ListsEveryBuiltInWithADescription) {
  const std::vector<PlannerInfo> list = planner_list();
  ASSERT_EQ(list.size(), 5u);
  std::vector<std::string> names;
  for (const PlannerInfo& p : list) {
    names.push_back(p.name);
    EXPECT_FALSE(p.description.empty()) << p.name;
    EXPECT_EQ(make_planner(p.name)->name(), p.name);
  }
  EXPECT_EQ(names, planner_names());
  EXPECT_EQ(names, (std::vector<std::string>{"thesis-grid", "direct", "astar", "prioritized",
                                             "thesis-grid-no-final-pivot"}));
}

// Facing the target already, a robot drives: no pivot at all, and it ends facing that way.
TEST(PlannerHeading, EveryPlannerButThesisGridDrivesStraightOnWhenFacingTheTarget) {
  for (const std::string& name : planner_names()) {
    SCOPED_TRACE(name);
    const auto p = make_planner(name);
    const Plan plan = plan_with(*p, {5, 2}, maps::Dir::kE, {5, 6});  // 4 cells East
    if (name == kThesisGridName) {
      // The thesis's convention: North first, back to North at the end.
      ASSERT_EQ(plan.steps.size(), 4u);
      EXPECT_EQ(plan.steps.front().kind, BehaviorKind::kPivot);
      EXPECT_EQ(plan.steps.back().kind, BehaviorKind::kPivot);
      EXPECT_NEAR(yaw_diff(plan.end_yaw, kPi / 2), 0, 1e-9);
      continue;
    }
    ASSERT_EQ(plan.steps.size(), 1u);
    EXPECT_EQ(plan.steps[0].kind, BehaviorKind::kMove);
    EXPECT_NEAR(plan.steps[0].value, 4 * kSq, 1e-9);
    EXPECT_NEAR(yaw_diff(plan.end_yaw, 0), 0, 1e-9) << "ends facing East";
  }
}

// From random cells and facings: every planner but thesis-grid ends on the target without a
// final pivot, facing its last move's heading (what end_yaw predicts), with at most one pivot
// per leg; thesis-grid ends facing North, its net rotation undone.
TEST(PlannerHeading, OnlyThesisGridPivotsBackToNorth) {
  Rng rng(2024);
  for (const std::string& name : planner_names()) {
    SCOPED_TRACE(name);
    const auto p = make_planner(name);
    int final_pivots = 0;
    for (int trial = 0; trial < 300; ++trial) {
      const Cell s{static_cast<int>(rng.uniform_int(0, 9)),
                        static_cast<int>(rng.uniform_int(0, 7))};
      const Cell t{static_cast<int>(rng.uniform_int(0, 9)),
                        static_cast<int>(rng.uniform_int(0, 7))};
      if (s == t) continue;
      const auto facing = static_cast<maps::Dir>(rng.uniform_int(0, 7));
      const Plan plan = plan_with(*p, s, facing, t);
      ASSERT_FALSE(plan.steps.empty()) << trial;
      const PlanRequest r = request(s, facing, t);
      const End e = play(r, plan, maps::dir_to_yaw(facing));
      EXPECT_NEAR(e.x, t.col, 1e-9) << trial;
      EXPECT_NEAR(e.y, -t.row, 1e-9) << trial;
      EXPECT_NEAR(yaw_diff(e.yaw, plan.end_yaw), 0, 1e-9) << trial;
      final_pivots += plan.steps.back().kind == BehaviorKind::kPivot ? 1 : 0;
      if (name == kThesisGridName) {
        EXPECT_NEAR(yaw_diff(e.yaw, kPi / 2), 0, 1e-9) << "thesis-grid ends facing North";
        // ... by a final pivot whenever its last leg does not run North.
        const bool north_leg = std::abs(yaw_diff(e.last_move_yaw, kPi / 2)) < 1e-9;
        EXPECT_EQ(plan.steps.back().kind == BehaviorKind::kPivot, !north_leg) << trial;
        continue;
      }
      EXPECT_NE(plan.steps.back().kind, BehaviorKind::kPivot) << trial;
      EXPECT_NEAR(yaw_diff(e.yaw, e.last_move_yaw), 0, 1e-9) << trial;
      if (name == kThesisGridNoPivotName) {
        EXPECT_LE(e.pivots, 2) << trial;  // one per leg
      }
    }
    if (name == kThesisGridName) {
      EXPECT_GT(final_pivots, 0) << "the thesis's pivot back to North";
    } else {
      EXPECT_EQ(final_pivots, 0);
    }
  }
}

// thesis-grid-no-final-pivot is thesis-grid's path (same cells) without its North turns.
TEST(PlannerHeading, NoFinalPivotVariantPassesTheThesisCells) {
  const ThesisGridPlanner thesis, variant(false);
  EXPECT_EQ(variant.name(), "thesis-grid-no-final-pivot");
  Rng rng(7);
  for (int trial = 0; trial < 300; ++trial) {
    const Cell s{static_cast<int>(rng.uniform_int(0, 9)),
                      static_cast<int>(rng.uniform_int(0, 7))};
    const Cell t{static_cast<int>(rng.uniform_int(0, 9)),
                      static_cast<int>(rng.uniform_int(0, 7))};
    const auto facing = static_cast<maps::Dir>(rng.uniform_int(0, 7));
    const PlanRequest r = request(s, facing, t);
    const Plan a = thesis.plan(r), b = variant.plan(r);
    EXPECT_EQ(a.cells, b.cells) << trial;
    EXPECT_LE(path_cost_m(b), path_cost_m(a) + 1e-9) << trial;
  }
  // From the start facing North, row 9 col 1 to row 1 col 2 (one diagonal NE, 7 North): the
  // thesis pivots -45, moves, pivots +45, moves 7 squares, and is North already; so does the
  // variant. To row 9 col 6 (5 East): the thesis turns back North at the end, the variant not.
  const PlanRequest north = request({9, 1}, maps::Dir::kN, {1, 2});
  EXPECT_EQ(thesis.plan(north).steps, variant.plan(north).steps);
  const PlanRequest east = request({9, 1}, maps::Dir::kN, {9, 6});
  const Plan te = thesis.plan(east), ve = variant.plan(east);
  EXPECT_EQ(te.steps, (std::vector<MotionStep>{{BehaviorKind::kPivot, -kPi / 2},
                                               {BehaviorKind::kMove, 5 * kSq},
                                               {BehaviorKind::kPivot, kPi / 2}}));
  EXPECT_EQ(ve.steps, (std::vector<MotionStep>{{BehaviorKind::kPivot, -kPi / 2},
                                               {BehaviorKind::kMove, 5 * kSq}}));
  EXPECT_NEAR(ve.end_yaw, 0, 1e-12);
}

}  // namespace
}  // namespace garcia::plan
