#include "plan/grid_search.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "map_test_util.h"

namespace garcia::plan {
namespace {

constexpr double kPi = std::numbers::pi;

TEST(GridSearch, HeadingsFollowTheDirOrderClockwiseFromNorth) {
  EXPECT_NEAR(heading_yaw(0), kPi / 2, 1e-12);   // N
  EXPECT_NEAR(heading_yaw(2), 0, 1e-12);         // E
  EXPECT_NEAR(heading_yaw(4), -kPi / 2, 1e-12);  // S
  EXPECT_NEAR(heading_yaw(6), kPi, 1e-12);       // W, wrapped to +pi
  EXPECT_NEAR(heading_yaw(7), 3 * kPi / 4, 1e-12);
  EXPECT_EQ(heading_of(maps::Dir::kSW), 5);
  EXPECT_EQ(heading_of(maps::Dir::kUnknown), 0);
}

TEST(GridSearch, PivotsTakeTheShorterWay) {
  EXPECT_NEAR(pivot_between(0, 2), -kPi / 2, 1e-12);  // N -> E: clockwise
  EXPECT_NEAR(pivot_between(2, 0), kPi / 2, 1e-12);
  EXPECT_NEAR(pivot_between(1, 7), kPi / 2, 1e-12);  // NE -> NW over North
  EXPECT_NEAR(pivot_between(0, 4), kPi, 1e-12);      // half turn: +pi
  EXPECT_NEAR(pivot_between(3, 3), 0, 1e-12);
  for (int a = 0; a < 8; ++a) {
    for (int b = 0; b < 8; ++b) {
      EXPECT_NEAR(std::remainder(heading_yaw(a) + pivot_between(a, b) - heading_yaw(b), 2 * kPi), 0,
                  1e-12);
    }
  }
}

TEST(GridSearch, StepAndOctileMetres) {
  EXPECT_NEAR(step_metres(2, 0.5), 0.5, 1e-12);
  EXPECT_NEAR(step_metres(3, 0.5), std::sqrt(2.0) * 0.5, 1e-12);
  EXPECT_NEAR(octile_metres({0, 0}, {3, 5}, 0.5), (2 + 3 * std::sqrt(2.0)) * 0.5, 1e-12);
  EXPECT_EQ(cell_label({4, 7}), "(4, 7)");
}

TEST(GridSearch, MoveRulesBlockCornersAvoidedAndExtraCells) {
  const maps::OccupancyMap m = testing::make_map(4, 4, {{{1, 1}, "box_a"}});
  MoveRules rules(maps::GridSpec{4, 4, 0.5}, &m, {{3, 3}});
  EXPECT_FALSE(rules.can_move({2, 1}, 1)) << "NE past box_a's corner";
  EXPECT_TRUE(rules.can_move({2, 1}, 2));
  EXPECT_FALSE(rules.can_move({0, 0}, 6)) << "off the map";
  EXPECT_FALSE(rules.can_move({3, 2}, 2)) << "into an avoided cell";
  EXPECT_TRUE(rules.can_move({1, 1}, 2)) << "out of a blocked cell";
  rules.block({0, 2});
  EXPECT_FALSE(rules.can_move({0, 1}, 2));
  EXPECT_EQ(rules.target_problem({0, 2}), "occupied by a robot");
  rules.unblock({0, 2});
  EXPECT_TRUE(rules.can_move({0, 1}, 2));
  EXPECT_EQ(rules.target_problem({1, 1}), "blocked by 'box_a'");
  EXPECT_EQ(rules.target_problem({3, 3}), "avoided (seen occupied)");
  EXPECT_EQ(rules.target_problem({2, 2}), "");
  MoveRules open(maps::GridSpec{4, 4, 0.5}, nullptr, {{9, 9}});
  EXPECT_TRUE(open.can_move({2, 1}, 1)) << "no map: all free; off-map avoids are ignored";
}

}  // namespace
}  // namespace garcia::plan
