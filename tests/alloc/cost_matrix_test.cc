#include "alloc/cost_matrix.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>

namespace garcia::alloc {
namespace {

TEST(CostMatrix, FromRowsKeepsRowMajorOrder) {
  const CostMatrix c = CostMatrix::from_rows({{1, 2, 3}, {4, 5, 6}});
  EXPECT_EQ(c.rows(), 2);
  EXPECT_EQ(c.cols(), 3);
  EXPECT_EQ(c.at(1, 2), 6);
  EXPECT_EQ(c.row(1)[0], 4);
  const CostMatrix t = c.transposed();
  EXPECT_EQ(t.rows(), 3);
  EXPECT_EQ(t.at(2, 1), 6);
}

TEST(CostMatrix, RaggedRowsAreRejected) {
  EXPECT_THROW(CostMatrix::from_rows({{1, 2}, {3}}), std::invalid_argument);
}

TEST(CostMatrix, NonFiniteEntryIsNamed) {
  CostMatrix c(2, 2, 1.0);
  c.at(1, 0) = std::numeric_limits<double>::quiet_NaN();
  try {
    c.check_finite();
    FAIL() << "expected a throw";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("robot 1 to target 0"), std::string::npos);
  }
}

TEST(Validity, NeedsMinPairsAndDistinctTargets) {
  EXPECT_TRUE(is_valid({0, 1}, 2, 3));
  EXPECT_TRUE(is_valid({-1, 0, -1}, 3, 1));
  EXPECT_FALSE(is_valid({0, 0}, 2, 2));   // a target twice
  EXPECT_FALSE(is_valid({0, -1}, 2, 2));  // one pair short
  EXPECT_FALSE(is_valid({0, 3}, 2, 3));   // out of range
  EXPECT_FALSE(is_valid({0}, 2, 2));      // wrong length
  EXPECT_TRUE(is_valid({}, 0, 4));
  EXPECT_TRUE(is_valid({-1, -1}, 2, 0));
  EXPECT_EQ(validity_problem({2, 2, -1}, 3, 3), "target 2 given to robots 0 and 1");
}

TEST(Validity, TotalCostSkipsUnassigned) {
  const CostMatrix c = CostMatrix::from_rows({{1, 2}, {3, 4}, {5, 6}});
  EXPECT_DOUBLE_EQ(total_cost(c, {1, -1, 0}), 7.0);
}

}  // namespace
}  // namespace garcia::alloc
