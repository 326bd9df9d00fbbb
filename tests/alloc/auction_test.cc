#include "alloc/auction.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "alloc/hungarian.h"
#include "alloc/round_runner.h"
#include "random_instances.h"

namespace garcia::alloc {
namespace {

TEST(Auction, WithinNEpsilonOfOptimal) {
  Rng rng(31);
  for (const double eps : {1e-3, 0.05, 0.5}) {
    AuctionConfig cfg;
    cfg.epsilon = eps;
    for (int t = 0; t < 1000; ++t) {
      const auto in = testing::random_instance(rng);
      const Solution s = AuctionAllocator(cfg).solve(in.costs);
      ASSERT_TRUE(s.converged);
      ASSERT_TRUE(is_valid(s.assignment, in.n, in.m)) << validity_problem(s.assignment, in.n, in.m);
      const double opt = total_cost(in.costs, hungarian_assignment(in.costs));
      const int size = std::max(in.n, in.m);  // the padded problem's size
      EXPECT_LE(total_cost(in.costs, s.assignment), opt + size * eps + 1e-9)
          << in.n << "x" << in.m << " eps " << eps;
    }
  }
}

// Spatial costs (robots and targets uniform in a 10 x 10 square, Euclidean distances), with
// eps-scaling as `arena bench alloc` runs it at n = 1000: the optimum within N * eps, no
// better than it, square and rectangular both ways.
TEST(Auction, SpatialCostsWithinNEpsilonWithScaling) {
  Rng rng(37);
  AuctionConfig cfg;  // epsilon 1e-3, from epsilon_start 1 by factors of 8
  for (const auto& [n, m] : std::vector<std::pair<int, int>>{{150, 150}, {120, 150}, {150, 120}}) {
    std::vector<double> rx, ry;
    for (int i = 0; i < n; ++i) rx.push_back(rng.uniform(0, 10)), ry.push_back(rng.uniform(0, 10));
    CostMatrix c(n, m);
    for (int j = 0; j < m; ++j) {
      const double tx = rng.uniform(0, 10), ty = rng.uniform(0, 10);
      for (int i = 0; i < n; ++i)
        c.at(i, j) =
            std::hypot(rx[static_cast<std::size_t>(i)] - tx, ry[static_cast<std::size_t>(i)] - ty);
    }
    const Solution s = AuctionAllocator(cfg).solve(c);
    ASSERT_TRUE(s.converged) << n << "x" << m;
    ASSERT_TRUE(is_valid(s.assignment, n, m)) << validity_problem(s.assignment, n, m);
    EXPECT_GT(s.rounds, 1);
    const double opt = total_cost(c, hungarian_assignment(c)), got = total_cost(c, s.assignment);
    EXPECT_LE(got, opt + std::max(n, m) * cfg.epsilon + 1e-9) << n << "x" << m;
    EXPECT_GE(got, opt - 1e-9) << n << "x" << m;
  }
}

TEST(Auction, IntegerCostsWithSmallEpsilonAreOptimal) {
  Rng rng(33);
  for (int t = 0; t < 10; ++t) {
    const int n = static_cast<int>(rng.uniform_int(20, 60)),
              m = static_cast<int>(rng.uniform_int(20, 60));
    CostMatrix c(n, m);
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < m; ++j) c.at(i, j) = static_cast<double>(rng.uniform_int(0, 100));
    AuctionConfig cfg;
    cfg.epsilon = 0.9 / std::max(n, m);  // N*eps < 1: an integer optimum is reached exactly
    cfg.epsilon_start = 20;
    const Solution s = AuctionAllocator(cfg).solve(c);
    ASSERT_TRUE(is_valid(s.assignment, n, m));
    EXPECT_DOUBLE_EQ(total_cost(c, s.assignment), total_cost(c, hungarian_assignment(c)));
  }
}

TEST(Auction, DistributedRobotsAgreeWithTheCentralizedRun) {
  Rng rng(35);
  AuctionConfig cfg;
  for (int t = 0; t < 300; ++t) {
    const auto in = testing::random_instance(rng);
    const Solution central = AuctionAllocator(cfg).solve(in.costs);
    const Solution dist = run_rounds(in.costs, [&] { return std::make_unique<AuctionRobot>(cfg); });
    EXPECT_TRUE(dist.agreed);
    EXPECT_TRUE(dist.converged);
    EXPECT_EQ(dist.assignment, central.assignment);
    EXPECT_EQ(dist.rounds, central.rounds);
    EXPECT_EQ(central.iterations, central.rounds);
    EXPECT_EQ(dist.iterations, dist.rounds);
    EXPECT_EQ(dist.messages, static_cast<long long>(dist.rounds) * in.n * (in.n - 1));
  }
}

TEST(Auction, BidsSurviveSixSignificantDigits) {
  // Even if the amount travelled as a 6-digit float, prices snap back to the epsilon grid.
  Rng rng(37);
  AuctionConfig cfg;
  for (int t = 0; t < 100; ++t) {
    const auto in = testing::random_instance(rng);
    auto lossy = [&] {
      struct Lossy : AuctionRobot {
        using AuctionRobot::AuctionRobot;
        Step advance(int round, const std::vector<std::vector<double>>& rx) override {
          std::vector<std::vector<double>> r = rx;
          for (auto& v : r) v[1] = wire_round(v[1]);
          return AuctionRobot::advance(round, r);
        }
      };
      return std::make_unique<Lossy>(cfg);
    };
    const Solution d = run_rounds(in.costs, lossy);
    EXPECT_EQ(d.assignment, AuctionAllocator(cfg).solve(in.costs).assignment);
  }
}

TEST(Auction, RejectsMalformedBids) {
  AuctionRobot r;
  const std::vector<double> own = {1.0, 2.0};
  r.begin(2, 0, own);
  EXPECT_THROW(r.advance(0, {{0, 1.0}}), std::invalid_argument);              // one robot missing
  EXPECT_THROW(r.advance(0, {{0, 1.0}, {0.5, 1.0}}), std::invalid_argument);  // target 0.5
  EXPECT_THROW(r.advance(0, {{0, 1.0}, {7, 1.0}}), std::invalid_argument);    // no target 7
  EXPECT_THROW(r.advance(0, {{0, 1.0}, {1}}), std::invalid_argument);         // short vector
}

TEST(Auction, ParamsAreChecked) {
  EXPECT_EQ(auction_config_from({{"epsilon", "0.01"}}).epsilon, 0.01);
  EXPECT_THROW(auction_config_from({{"epsilon", "0"}}), std::invalid_argument);
  EXPECT_THROW(auction_config_from({{"bogus", "1"}}), std::invalid_argument);
  EXPECT_THROW(auction_config_from({{"scaling", "x"}}), std::invalid_argument);
}

}  // namespace
}  // namespace garcia::alloc
