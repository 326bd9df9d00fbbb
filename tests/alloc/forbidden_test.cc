// Forbidden pairs (+inf costs, src/alloc/forbidden.*): NaN and -inf refused by entry, the
// feasibility check against brute force, and its messages naming the robots or targets short
// of finite partners.
#include "alloc/forbidden.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "brute_force.h"
#include "core/rng.h"

namespace garcia::alloc {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

std::string error_of(const CostMatrix& c) {
  try {
    check_no_nan_or_minus_inf(c);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

TEST(Forbidden, NanAndMinusInfAreRefusedByEntryPlusInfIsNot) {
  EXPECT_EQ(error_of(CostMatrix::from_rows({{1, kInf}, {kInf, 2}})), "");
  EXPECT_FALSE(has_forbidden_pairs(CostMatrix::from_rows({{1, 2}, {3, 4}})));
  EXPECT_TRUE(has_forbidden_pairs(CostMatrix::from_rows({{1, 2}, {kInf, 4}})));
  EXPECT_EQ(error_of(CostMatrix::from_rows({{1, 2}, {3, std::nan("")}})),
            "cost of robot 1 to target 1 is NaN: costs are numbers, or inf for a forbidden pair");
  EXPECT_EQ(error_of(CostMatrix::from_rows({{1, -kInf}, {3, 4}})),
            "cost of robot 0 to target 1 is -inf: costs are numbers, or inf for a forbidden pair");
}

TEST(Forbidden, InfeasibleExactlyWhenNoFiniteFullAssignmentExists) {
  Rng rng(11);
  int infeasible = 0;
  for (int t = 0; t < 3000; ++t) {
    const int n = static_cast<int>(rng.uniform_int(1, 6));
    const int m = static_cast<int>(rng.uniform_int(1, 6));
    const double p = rng.uniform();  // share of forbidden pairs, 0..1
    CostMatrix c(n, m);
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < m; ++j) c.at(i, j) = rng.uniform() < p ? kInf : rng.uniform();
    const bool brute = std::isfinite(testing::brute_force_min_cost(c));
    const std::string why = infeasibility(c);
    EXPECT_EQ(why.empty(), brute) << n << "x" << m << " instance " << t << ": " << why;
    infeasible += why.empty() ? 0 : 1;
  }
  EXPECT_GT(infeasible, 300);  // both outcomes are exercised
  EXPECT_LT(infeasible, 2700);
}

TEST(Forbidden, MessagesNameTheRobotsOrTargetsShortOfPartners) {
  EXPECT_EQ(infeasibility(CostMatrix::from_rows({{1, 2}, {kInf, kInf}})),
            "cost matrix is infeasible: robot 1 has no finite cost to any target; inf marks a "
            "forbidden pair, and every robot needs a target when there are at least as many "
            "targets");
  EXPECT_EQ(infeasibility(CostMatrix::from_rows({{1, kInf, kInf}, {2, kInf, kInf}, {1, 1, 1}})),
            "cost matrix is infeasible: robots 0 and 1 have finite costs only to target 0 (1 for "
            "2); inf marks a forbidden pair, and every robot needs a target when there are at "
            "least as many targets");
  // More robots than targets: every target needs a robot.
  EXPECT_EQ(infeasibility(CostMatrix::from_rows({{1, kInf}, {2, kInf}, {3, kInf}})),
            "cost matrix is infeasible: target 1 has no robot with a finite cost; inf marks a "
            "forbidden pair, and every target needs a robot when there are at least as many "
            "robots");
  EXPECT_EQ(infeasibility(CostMatrix::from_rows({{1, 1, 1}, {kInf, kInf, 1}})), "");
}

TEST(Forbidden, AGivenForbiddenPairIsNamed) {
  const CostMatrix c = CostMatrix::from_rows({{1, kInf}, {kInf, 2}});
  EXPECT_EQ(forbidden_pair_given(c, {0, 1}), "");
  EXPECT_EQ(forbidden_pair_given(c, {1, 0}), "robot 0 was given target 1, a forbidden pair (cost inf)");
  EXPECT_EQ(forbidden_pair_given(c, {-1, 0}), "robot 1 was given target 0, a forbidden pair (cost inf)");
}

}  // namespace
}  // namespace garcia::alloc
