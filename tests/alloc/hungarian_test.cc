#include "alloc/hungarian.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "alloc/greedy.h"
#include "brute_force.h"
#include "jv_reference.h"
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

// +inf entries are forbidden pairs: never assigned, and the optimum over the allowed pairs is
// brute force's; a matrix with no finite full assignment is refused with the reason.
TEST(Hungarian, ForbiddenPairsEqualBruteForceAndInfeasibleIsRefused) {
  Rng rng(17);
  int feasible = 0, refused = 0;
  for (int t = 0; t < 1500; ++t) {
    auto in = testing::random_instance(rng, 1, 7);
    const double share = 0.6 * rng.uniform();
    for (int i = 0; i < in.n; ++i)
      for (int j = 0; j < in.m; ++j)
        if (rng.uniform() < share) in.costs.at(i, j) = std::numeric_limits<double>::infinity();
    const double best = testing::brute_force_min_cost(in.costs);
    if (!std::isfinite(best)) {
      EXPECT_THROW(hungarian_assignment(in.costs), std::invalid_argument) << "instance " << t;
      ++refused;
      continue;
    }
    const Assignment a = hungarian_assignment(in.costs);
    ASSERT_TRUE(is_valid(a, in.n, in.m)) << validity_problem(a, in.n, in.m);
    EXPECT_NEAR(total_cost(in.costs, a), best, 1e-9) << in.n << "x" << in.m << " instance " << t;
    ++feasible;
  }
  EXPECT_GT(feasible, 500);
  EXPECT_GT(refused, 50);  // 76 with this seed: both outcomes are exercised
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

// Robots and targets uniform in a side x side square, cost = Euclidean distance (the instances
// robots produce), or i.i.d. uniform costs in [0, side); n x m either way.
CostMatrix spatial_costs(Rng& rng, int n, int m, double side) {
  std::vector<double> rx, ry;
  for (int i = 0; i < n; ++i)
    rx.push_back(rng.uniform(0, side)), ry.push_back(rng.uniform(0, side));
  CostMatrix c(n, m);
  for (int j = 0; j < m; ++j) {
    const double tx = rng.uniform(0, side), ty = rng.uniform(0, side);
    for (int i = 0; i < n; ++i)
      c.at(i, j) =
          std::hypot(rx[static_cast<std::size_t>(i)] - tx, ry[static_cast<std::size_t>(i)] - ty);
  }
  return c;
}
CostMatrix uniform_costs(Rng& rng, int n, int m, double side) {
  CostMatrix c(n, m);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < m; ++j) c.at(i, j) = rng.uniform(0, side);
  return c;
}

void expect_optimal_small(const CostMatrix& c, const std::string& what) {
  const Assignment a = hungarian_assignment(c);
  ASSERT_TRUE(is_valid(a, c.rows(), c.cols()))
      << what << ": " << validity_problem(a, c.rows(), c.cols());
  const double best = testing::brute_force_min_cost(c);
  EXPECT_NEAR(total_cost(c, a), best, 1e-9 * std::max(1.0, std::abs(best)))
      << what << " " << c.rows() << "x" << c.cols();
}

TEST(Hungarian, SpatialAndUniformEqualBruteForceBothWays) {
  Rng rng(41);
  for (int t = 0; t < 600; ++t) {
    const int n = static_cast<int>(rng.uniform_int(1, 7)),
              m = static_cast<int>(rng.uniform_int(1, 7));
    expect_optimal_small(spatial_costs(rng, n, m, 100.0), "spatial " + std::to_string(t));
    expect_optimal_small(uniform_costs(rng, n, m, 100.0), "uniform " + std::to_string(t));
  }
}

// Costs near 1e12 keep their full precision through the reductions (brute force prunes on
// partial sums, so it needs them non-negative); shifted below zero they give the previous
// solver's optimum.
TEST(Hungarian, LargeAndNegativeValues) {
  Rng rng(43);
  for (int t = 0; t < 200; ++t) {
    const int n = static_cast<int>(rng.uniform_int(1, 7)),
              m = static_cast<int>(rng.uniform_int(1, 7));
    CostMatrix c = spatial_costs(rng, n, m, 1e12);
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < m; ++j) c.at(i, j) += 5e11;
    expect_optimal_small(c, "large " + std::to_string(t));
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < m; ++j) c.at(i, j) -= 1.5e12;
    const Assignment a = hungarian_assignment(c);
    ASSERT_TRUE(is_valid(a, n, m));
    const double ref = total_cost(c, testing::jv_reference_assignment(c));
    EXPECT_NEAR(total_cost(c, a), ref, 1e-12 * std::abs(ref)) << "negative " << t;
  }
  CostMatrix c = uniform_costs(rng, 120, 120, 1e12);
  const Assignment a = hungarian_assignment(c);
  ASSERT_TRUE(is_valid(a, 120, 120));
  const double ref = total_cost(c, testing::jv_reference_assignment(c));
  EXPECT_NEAR(total_cost(c, a), ref, 1e-12 * ref);
}

// Against the solver this one replaced, at sizes brute force cannot reach: seeded spatial,
// uniform and integer (many ties) instances, square and rectangular both ways.
TEST(Hungarian, SameOptimumAsThePreviousSolver) {
  Rng rng(47);
  const std::vector<std::pair<int, int>> shapes = {{150, 150}, {300, 300}, {1, 40},    {40, 1},
                                                   {120, 260}, {260, 120}, {199, 200}, {200, 199}};
  for (const auto& [n, m] : shapes) {
    CostMatrix ties(n, m);
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < m; ++j) ties.at(i, j) = static_cast<double>(rng.uniform_int(0, 4));
    const std::vector<std::pair<std::string, CostMatrix>> cases = {
        {"spatial", spatial_costs(rng, n, m, 100.0)},
        {"uniform", uniform_costs(rng, n, m, 100.0)},
        {"ties", ties}};
    for (const auto& [what, c] : cases) {
      const Assignment a = hungarian_assignment(c);
      ASSERT_TRUE(is_valid(a, n, m)) << what << ": " << validity_problem(a, n, m);
      const double ref = total_cost(c, testing::jv_reference_assignment(c));
      EXPECT_NEAR(total_cost(c, a), ref, 1e-9 * std::max(1.0, ref)) << what << " " << n << "x" << m;
    }
  }
}

// The same matrix always gives the same assignment (robots must agree on it).
TEST(Hungarian, Deterministic) {
  Rng rng(53);
  const CostMatrix c = spatial_costs(rng, 200, 230, 10.0);
  EXPECT_EQ(hungarian_assignment(c), hungarian_assignment(c));
}

}  // namespace
}  // namespace garcia::alloc
