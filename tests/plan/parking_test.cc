#include "plan/parking.h"

#include <gtest/gtest.h>

#include "map_test_util.h"

namespace garcia::plan {
namespace {

// 5 x 7 with a wall down column 3 open only at (2, 3): the one way between the halves.
maps::OccupancyMap walled() {
  return testing::make_map(
      5, 7, {{{0, 3}, "wall"}, {{1, 3}, "wall"}, {{3, 3}, "wall"}, {{4, 3}, "wall"}});
}

maps::GridSpec grid_of(const maps::OccupancyMap& m) {
  maps::GridSpec g;
  g.rows = m.rows;
  g.cols = m.cols;
  return g;
}

TEST(Parking, TheGapInAWallIsACutAndAnOpenCellIsNot) {
  const maps::OccupancyMap m = walled();
  const MoveRules rules(grid_of(m), &m, {});
  EXPECT_TRUE(must_pass(rules, {2, 0}, {2, 6}, {2, 3}));
  EXPECT_TRUE(must_pass(rules, {0, 0}, {4, 6}, {2, 3}));   // from any cell of one half
  EXPECT_FALSE(must_pass(rules, {2, 0}, {2, 6}, {1, 5}));  // beside the way: can go round
  EXPECT_FALSE(must_pass(rules, {0, 0}, {4, 2}, {2, 3}));  // both in the same half
  EXPECT_FALSE(must_pass(rules, {2, 3}, {2, 6}, {2, 3}));  // its own start or target
  EXPECT_FALSE(must_pass(rules, {2, 0}, {2, 3}, {2, 3}));
}

TEST(Parking, NothingToPassWithoutAMap) {
  const maps::OccupancyMap none;
  maps::GridSpec g;
  g.rows = 5;
  g.cols = 7;
  const MoveRules rules(g, &none, {});
  EXPECT_TRUE(peers_needing(rules, {{{2, 0}, {2, 6}}}, {2, 3}).empty());
}

TEST(Parking, OnlyThePeersThatMustPassAreNamed) {
  const maps::OccupancyMap m = walled();
  const MoveRules rules(grid_of(m), &m, {});
  const std::vector<ParkingPeer> peers = {{{2, 0}, {2, 6}},   // across: needs the gap
                                          {{0, 0}, {4, 1}},   // stays on the left
                                          {{4, 6}, {0, 0}}};  // across the other way
  EXPECT_EQ(peers_needing(rules, peers, {2, 3}), (std::vector<int>{0, 2}));
}

TEST(Parking, WaitsNextToTheTargetOnItsOwnSideOffTheOthersPaths) {
  const maps::OccupancyMap m = walled();
  const MoveRules rules(grid_of(m), &m, {});
  const std::vector<ParkingPeer> peers = {{{2, 0}, {2, 6}}};
  // The gap's neighbours (2, 2) and (2, 4) are cuts too; of the cells two moves from the gap,
  // (1, 4) and (1, 5) are one move from the robot at (0, 5): the first in row order wins.
  const auto w = waiting_cell(rules, {0, 5}, {2, 3}, peers, {0});
  ASSERT_TRUE(w);
  EXPECT_EQ(*w, (Cell{1, 4}));
  // With the peer planned through (1, 4), the cell off its path is taken instead.
  const auto off = waiting_cell(rules, {0, 5}, {2, 3}, peers, {0}, {{2, 0}, {1, 4}, {2, 6}});
  ASSERT_TRUE(off);
  EXPECT_NE(*off, (Cell{1, 4}));
  EXPECT_FALSE(must_pass(rules, {2, 0}, {2, 6}, *off));
}

TEST(Parking, NoWaitingCellWhenEveryOtherCellIsACut) {
  // A 1 x 4 corridor: every inner cell is on the only way from one end to the other.
  const maps::OccupancyMap m = testing::make_map(1, 4);
  const MoveRules rules(grid_of(m), &m, {});
  const std::vector<ParkingPeer> peers = {{{0, 0}, {0, 3}}};
  EXPECT_FALSE(waiting_cell(rules, {0, 1}, {0, 2}, peers, {0}));
}

}  // namespace
}  // namespace garcia::plan
