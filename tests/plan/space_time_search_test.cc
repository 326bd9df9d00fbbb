#include "plan/space_time_search.h"

#include <gtest/gtest.h>

#include <numbers>

namespace garcia::plan {
namespace {

constexpr double kNorth = std::numbers::pi / 2;

struct Rig {
  MoveRules rules{maps::GridSpec{3, 5, 0.5}, nullptr, {}};
  ReservationTable table{15, 4};
  MotionTiming timing{0.5, 0.2, 0.5, 0.25};
  SpaceTimeQuery query(Cell s, Cell t, double yaw = kNorth) {
    return {&rules, &table, &timing, s, t, yaw, 400};
  }
};

TEST(SpaceTimeSearch, AloneItDrivesStraightThere) {
  Rig rig;
  const auto r = space_time_search(rig.query({2, 0}, {0, 0}));
  ASSERT_TRUE(r.found) << r.why;
  ASSERT_EQ(r.actions.size(), 1u);
  EXPECT_EQ(r.actions[0].kind, TimedAction::Kind::kMove);
  EXPECT_EQ(r.actions[0].cells, 2);
  EXPECT_EQ(r.arrival, rig.timing.run(2, false).slots);
}

TEST(SpaceTimeSearch, WaitsForACellAnotherRobotCrosses) {
  Rig rig;
  // Another robot covers (1,0) during slots [0, 40): with the margin, taken until 44.
  rig.table.reserve(rig.rules.index({1, 0}), 0, 40);
  const auto r = space_time_search(rig.query({2, 0}, {0, 0}));
  ASSERT_TRUE(r.found) << r.why;
  ASSERT_FALSE(r.actions.empty());
  for (const auto& a : r.actions) {
    for (const auto& c : rig.timing.covered(a)) {
      if (c.cell == Cell{1, 0}) {
        EXPECT_GE(c.begin, 44);
      }
    }
  }
}

TEST(SpaceTimeSearch, ArrivesOnlyWhenTheTargetStaysFree) {
  Rig rig;
  rig.table.reserve(rig.rules.index({0, 0}), 100, 104);  // someone passes the target later
  const auto r = space_time_search(rig.query({2, 0}, {0, 0}));
  ASSERT_TRUE(r.found) << r.why;
  EXPECT_GE(r.arrival, 108);
  rig.table.hold(rig.rules.index({0, 0}), 200);  // and then somebody stays there
  const auto never = space_time_search(rig.query({2, 0}, {0, 0}));
  EXPECT_FALSE(never.found);
  EXPECT_NE(never.why, "");
}

TEST(SpaceTimeSearch, FirstPivotFromTheRealYawAndNoRouteReported) {
  Rig rig;
  const auto r = space_time_search(rig.query({2, 0}, {2, 3}, kNorth + 0.2));
  ASSERT_TRUE(r.found);
  ASSERT_GE(r.actions.size(), 2u);
  EXPECT_EQ(r.actions[0].kind, TimedAction::Kind::kPivot);
  EXPECT_NEAR(r.actions[0].value, -kNorth - 0.2, 1e-12);  // to East
  for (int row = 0; row < 3; ++row) rig.rules.block({row, 2});
  const auto none = space_time_search(rig.query({2, 0}, {2, 3}));
  EXPECT_FALSE(none.found);
  EXPECT_EQ(none.why, "every route is blocked");
}

}  // namespace
}  // namespace garcia::plan
