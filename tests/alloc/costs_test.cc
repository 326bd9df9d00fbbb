#include "alloc/costs.h"

#include <gtest/gtest.h>

#include <cmath>

namespace garcia::alloc {
namespace {

TEST(Costs, CellDistanceIsEuclideanInCells) {
  EXPECT_DOUBLE_EQ(cell_distance({0, 0}, {3, 4}), 5.0);
  EXPECT_DOUBLE_EQ(cell_distance({2, 5}, {2, 5}), 0.0);
  EXPECT_DOUBLE_EQ(cell_distance({1, 1}, {0, 0}), std::sqrt(2.0));
  const CostMatrix c = distance_costs({{0, 0}, {9, 9}}, {{0, 1}, {9, 0}, {5, 5}});
  EXPECT_EQ(c.rows(), 2);
  EXPECT_EQ(c.cols(), 3);
  EXPECT_DOUBLE_EQ(c.at(1, 1), 9.0);
}

TEST(Costs, TieBreakIsBelowOneHundredthAndSeeded) {
  CostMatrix a(5, 7, 2.0), b(5, 7, 2.0);
  Rng r1(42), r2(42);
  add_tiebreak(a, r1);
  add_tiebreak(b, r2);
  bool all_equal_to_base = true;
  for (int i = 0; i < 5; ++i)
    for (int j = 0; j < 7; ++j) {
      EXPECT_GE(a.at(i, j), 2.0);
      EXPECT_LT(a.at(i, j), 2.0 + kTieBreakRange);
      EXPECT_EQ(a.at(i, j), b.at(i, j));
      if (a.at(i, j) != 2.0) all_equal_to_base = false;
    }
  EXPECT_FALSE(all_equal_to_base);
  CostMatrix c(5, 7, 2.0);
  Rng r3(43);
  add_tiebreak(c, r3);
  EXPECT_NE(a.at(0, 0), c.at(0, 0));
}

}  // namespace
}  // namespace garcia::alloc
