#include "agents/allocators/hungarian.h"

#include <gtest/gtest.h>

#include "agents/allocators/greedy.h"
#include "brute_force.h"
#include "random_instances.h"

namespace garcia::alloc {
namespace {

TEST(Hungarian, EqualsBruteForceUpToSeven) {
  Rng rng(3);
  for (int t = 0; t < 1200; ++t) {
    const auto in = testing::random_instance(rng, 1, 7);
    const Assignment a = hungarian_assignment(in.costs);
    ASSERT_TRUE(is_valid(a, in.n, in.m)) << validity_problem(a, in.n, in.m);
    EXPECT_NEAR(total_cost(in.costs, a), testing::brute_force_min_cost(in.costs), 1e-9)
        << in.n << "x" << in.m << " instance " << t;
  }
}

TEST(Hungarian, ExactTiesAndDegenerateCosts) {
  Rng rng(5);
  for (int t = 0; t < 300; ++t) {  // small integer costs: many ties, many equal optima
    const int n = static_cast<int>(rng.uniform_int(1, 7)),
              m = static_cast<int>(rng.uniform_int(1, 7));
    CostMatrix c(n, m);
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < m; ++j) c.at(i, j) = static_cast<double>(rng.uniform_int(0, 3));
    const Assignment a = hungarian_assignment(c);
    ASSERT_TRUE(is_valid(a, n, m));
    EXPECT_DOUBLE_EQ(total_cost(c, a), testing::brute_force_min_cost(c));
  }
  EXPECT_EQ(hungarian_assignment(CostMatrix(3, 3, 1.0)).size(), 3u);
  EXPECT_TRUE(is_valid(hungarian_assignment(CostMatrix(4, 4, 0.0)), 4, 4));
}

TEST(Hungarian, NegativeCostsAndSizeOne) {
  const CostMatrix c = CostMatrix::from_rows({{-5, 2}, {3, -1}});
  EXPECT_EQ(hungarian_assignment(c), (Assignment{0, 1}));
  EXPECT_EQ(hungarian_assignment(CostMatrix::from_rows({{4.0}})), Assignment{0});
  EXPECT_EQ(hungarian_assignment(CostMatrix::from_rows({{4.0, 1.0, 2.0}})), Assignment{1});
  EXPECT_EQ(hungarian_assignment(CostMatrix::from_rows({{4.0}, {1.0}, {2.0}})),
            (Assignment{-1, 0, -1}));
  EXPECT_EQ(hungarian_assignment(CostMatrix(0, 0)), Assignment{});
  EXPECT_EQ(hungarian_assignment(CostMatrix(2, 0)), (Assignment{-1, -1}));
}

TEST(Hungarian, LargerProblemsNeverWorseThanGreedy) {
  Rng rng(9);
  for (int t = 0; t < 20; ++t) {
    const auto in = testing::random_instance(rng, 30, 90, 100);
    const Assignment a = hungarian_assignment(in.costs);
    ASSERT_TRUE(is_valid(a, in.n, in.m));
    EXPECT_LE(total_cost(in.costs, a), total_cost(in.costs, greedy_assignment(in.costs)) + 1e-9);
  }
}

}  // namespace
}  // namespace garcia::alloc
