#include "alloc/greedy.h"

#include <gtest/gtest.h>

#include "random_instances.h"

namespace garcia::alloc {
namespace {

TEST(Greedy, TakesTheCheapestFreePairFirst) {
  const CostMatrix c = CostMatrix::from_rows({{1.0, 2.0}, {1.5, 10.0}});
  EXPECT_EQ(greedy_assignment(c), (Assignment{0, 1}));  // (0,0) first, then (1,1)
  const CostMatrix d = CostMatrix::from_rows({{3.0}, {1.0}, {2.0}});
  EXPECT_EQ(greedy_assignment(d), (Assignment{-1, 0, -1}));
}

TEST(Greedy, AlwaysValid) {
  Rng rng(21);
  for (int t = 0; t < 1000; ++t) {
    const auto in = testing::random_instance(rng);
    const Assignment a = greedy_assignment(in.costs);
    ASSERT_TRUE(is_valid(a, in.n, in.m)) << validity_problem(a, in.n, in.m);
  }
}

TEST(Greedy, OnePassSolverReportsNoIterations) {  // documented in Solution::iterations
  const Solution s = GreedyAllocator().solve(CostMatrix::from_rows({{1.0, 2.0}, {1.5, 10.0}}));
  EXPECT_EQ(s.assignment, (Assignment{0, 1}));
  EXPECT_EQ(s.iterations, 0);
}

}  // namespace
}  // namespace garcia::alloc
