// CBBA's properties (Choi, Brunet and How 2009) on seeded random instances: conflict-free and
// agreed at convergence on any connected graph, settled within tasks x diameter rounds, equal
// to sequential greedy with bundles of one, its plans against the exhaustive optimum.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <tuple>
#include <utility>

#include "alloc/cbba_allocator.h"
#include "alloc/cbba_runner.h"
#include "alloc/greedy.h"
#include "alloc/registry.h"
#include "alloc/route_optimum.h"
#include "alloc/ssi_auction.h"
#include "brute_force.h"
#include "cbba_graphs.h"
#include "random_instances.h"
#include "route_instances.h"

namespace garcia::alloc {
namespace {

GraphAt fixed(Adjacency g) {
  return [g](int) { return g; };
}

Assignment first_tasks(const CbbaRun& run) {
  Assignment a;
  for (const auto& p : run.paths) a.push_back(p.empty() ? -1 : p.front());
  return a;
}

// 200 random instances (1..8 robots and targets) on 200 random connected graphs, bundles of
// one and of several tasks: every run settles, agrees, holds no task twice, within the bound.
TEST(Cbba, ConflictFreeAndWithinTheBoundOnRandomConnectedGraphs) {
  Rng rng(2301);
  int worst_bound_use = 0, widest = 0;
  for (int t = 0; t < 200; ++t) {
    const testing::Instance in = testing::random_instance(rng);
    const RouteProblem rp = testing::random_route_problem(rng, in.n, in.m);
    const Adjacency g = testing::random_connected_graph(rng, in.n, rng.uniform(0.0, 0.5));
    ASSERT_TRUE(is_connected(g));
    const int d = std::max(1, graph_diameter(g));
    widest = std::max(widest, d);
    for (const auto& [len, score] : {std::pair{1, CbbaScoreKind::kLinear},
                                     {1, CbbaScoreKind::kExp}, {2, CbbaScoreKind::kLinear},
                                     {0, CbbaScoreKind::kLinear}, {0, CbbaScoreKind::kExp}}) {
      CbbaConfig c;
      c.bundle_length = len;
      c.score = score;
      const CostMatrix& costs = len == 1 ? in.costs : rp.robot_task;
      const CbbaRun run = run_cbba(costs, rp.task_task, c, fixed(g));
      SCOPED_TRACE("instance " + std::to_string(t) + " n=" + std::to_string(in.n) +
                   " m=" + std::to_string(in.m) + " diameter=" + std::to_string(d) +
                   " bundle_length=" + std::to_string(len) +
                   (score == CbbaScoreKind::kExp ? " exp" : " linear"));
      ASSERT_TRUE(run.converged);
      EXPECT_TRUE(run.agreed);
      EXPECT_TRUE(run.conflict_free);
      EXPECT_LE(run.settled_round, in.m * d);
      worst_bound_use = std::max(worst_bound_use, 100 * run.settled_round / (in.m * d));
      if (len == 1) {  // one task each, and with diminishing marginal gain: greedy's answer
        EXPECT_TRUE(is_valid(first_tasks(run), in.n, in.m));
        EXPECT_EQ(first_tasks(run), greedy_assignment(in.costs));
      } else {  // every task on exactly one route when bundles can hold them all
        const int cap = len == 0 ? in.m : len * in.n;
        if (cap >= in.m) {
          EXPECT_EQ(route_problem_of(run.paths, in.n, in.m), "");
        }
      }
    }
  }
  std::printf("settled_round at most %d%% of tasks x diameter; diameters up to %d\n",
              worst_bound_use, widest);
}

// Bundles of one with everyone in range is sequential greedy, ties broken as `greedy` does
// (lower robot, then lower target): with the thesis's tie-break and on integer costs full of
// exact ties.
TEST(Cbba, FullGraphBundlesOfOneEqualSequentialGreedy) {
  AllocatorRegistry reg;
  auto cbba = reg.make("cbba");
  Rng rng(2302);
  for (int t = 0; t < 500; ++t) {
    testing::Instance in = testing::random_instance(rng, 1, 10);
    if (t % 2) {  // integers 0..3: many equal costs
      for (int i = 0; i < in.n; ++i)
        for (int j = 0; j < in.m; ++j) in.costs.at(i, j) = std::floor(in.costs.at(i, j) / 3);
    }
    const Solution s = cbba->solve(in.costs);
    ASSERT_EQ(s.assignment, greedy_assignment(in.costs)) << "instance " << t;
    EXPECT_TRUE(s.converged && s.agreed);
    EXPECT_LE(s.iterations, in.m);  // diameter 1
  }
}

TEST(Cbba, RectangularProblems) {
  const CostMatrix more_robots = CostMatrix::from_rows({{5, 1}, {1, 5}, {2, 2}, {0.5, 0.6}});
  const CbbaRun a = run_cbba(more_robots, CostMatrix(), {}, fixed(full_graph(4)));
  EXPECT_EQ(first_tasks(a), (Assignment{1, -1, -1, 0}));  // 0.5 first, then robot 0 at 1
  const CostMatrix more_targets = CostMatrix::from_rows({{4, 3, 2, 1, 9}, {1, 2, 3, 4, 9}});
  const CbbaRun b = run_cbba(more_targets, CostMatrix(), {}, fixed(line_graph(2)));
  EXPECT_EQ(first_tasks(b), (Assignment{3, 0}));
  EXPECT_TRUE(a.agreed && a.conflict_free && b.agreed && b.conflict_free);
}

// +inf marks a pair that may not be assigned: never bid on, so never given; the rest is
// greedy over the allowed pairs.
TEST(Cbba, ForbiddenPairsAreNeverAssigned) {
  constexpr double kNo = std::numeric_limits<double>::infinity();
  Rng rng(2303);
  for (int t = 0; t < 200; ++t) {
    testing::Instance in = testing::random_instance(rng);
    for (int i = 0; i < in.n; ++i)
      for (int j = 0; j < in.m; ++j)
        if (rng.uniform() < 0.3) in.costs.at(i, j) = kNo;
    const Adjacency g = testing::random_connected_graph(rng, in.n, 0.3);
    const CbbaRun run = run_cbba(in.costs, CostMatrix(), {}, fixed(g));
    ASSERT_TRUE(run.converged && run.agreed && run.conflict_free);
    // Greedy over the finite pairs only, ties as `greedy`.
    std::vector<std::tuple<double, int, int>> pairs;
    for (int i = 0; i < in.n; ++i)
      for (int j = 0; j < in.m; ++j)
        if (std::isfinite(in.costs.at(i, j))) pairs.emplace_back(in.costs.at(i, j), i, j);
    std::sort(pairs.begin(), pairs.end());
    Assignment want(static_cast<std::size_t>(in.n), -1);
    std::vector<char> taken(static_cast<std::size_t>(in.m), 0);
    for (const auto& [c, i, j] : pairs)
      if (want[static_cast<std::size_t>(i)] < 0 && !taken[static_cast<std::size_t>(j)]) {
        want[static_cast<std::size_t>(i)] = j;
        taken[static_cast<std::size_t>(j)] = 1;
      }
    EXPECT_EQ(first_tasks(run), want) << "instance " << t;
  }
  // The registry's solve refuses them, as every built-in does on a matrix.
  AllocatorRegistry reg;
  EXPECT_THROW(reg.make("cbba")->solve(CostMatrix::from_rows({{1, kNo}})), std::invalid_argument);
}

// A graph split in two for the first rounds: each half settles on its own (and may disagree
// with the other); once the halves are joined the team settles on greedy's answer.
TEST(Cbba, RecoversWhenASplitGraphJoins) {
  Rng rng(2304);
  for (int t = 0; t < 50; ++t) {
    const testing::Instance in = testing::random_instance(rng, 4, 8);
    Adjacency split = testing::empty_graph(in.n);
    for (int a = 0; a < in.n; ++a)
      for (int b = 0; b < in.n; ++b)
        if ((a < in.n / 2) == (b < in.n / 2))
          split[static_cast<std::size_t>(a)][static_cast<std::size_t>(b)] = 1;
    const Adjacency joined = line_graph(in.n);
    const int join_at = 2 * in.m + 3;  // every half has settled by then
    CbbaConfig c;
    c.quiet_rounds = join_at;  // so the settled halves do not end the run before the join
    const CbbaRun run = run_cbba(in.costs, CostMatrix(), c, [&](int r) {
      return r < join_at ? split : joined;
    });
    ASSERT_TRUE(run.converged && run.agreed && run.conflict_free) << "instance " << t;
    EXPECT_GT(run.rounds, join_at);
    EXPECT_EQ(first_tasks(run), greedy_assignment(in.costs)) << "instance " << t;
  }
}

// Small instances against the exhaustive optimum: bundles of one by total cost (and by
// total score, where greedy matching keeps at least half), routes by sum and makespan.
TEST(Cbba, PlanValueAgainstTheExhaustiveOptimum) {
  Rng rng(2305);
  double worst = 1, mean = 0;
  int runs = 0;
  for (int t = 0; t < 200; ++t) {
    const testing::Instance in = testing::random_instance(rng, 1, 6);
    const Solution s = CbbaAllocator({}).solve(in.costs);
    const double opt = testing::brute_force_min_cost(in.costs);
    const double cost = total_cost(in.costs, s.assignment);
    ASSERT_GE(cost, opt - 1e-9);
    const double ratio = opt > 0 ? cost / opt : 1.0;
    worst = std::max(worst, ratio);
    mean += ratio;
    ++runs;
    // Scores c_max + 1 - cost: greedy keeps at least half of the best total score.
    CostMatrix score = in.costs;
    double c_max = 0;
    for (double v : in.costs.data()) c_max = std::max(c_max, v);
    for (int i = 0; i < in.n; ++i)
      for (int j = 0; j < in.m; ++j) score.at(i, j) = -(c_max + 1 - in.costs.at(i, j));
    const double best_score = -testing::brute_force_min_cost(score);
    EXPECT_GE(-total_cost(score, s.assignment), 0.5 * best_score - 1e-9);
  }
  std::printf("bundles of one: cost / optimum mean %.4f worst %.4f over %d instances\n",
              mean / runs, worst, runs);
  double sum_worst = 1, sum_mean = 0, span_mean = 0;
  CbbaConfig routes;
  routes.bundle_length = 0;
  for (int t = 0; t < 60; ++t) {
    const RouteProblem p = testing::random_route_problem(
        rng, static_cast<int>(rng.uniform_int(1, 3)), static_cast<int>(rng.uniform_int(1, 6)));
    const RouteSolution s = CbbaRouteAllocator(routes).solve(p);
    ASSERT_EQ(route_problem_of(s.routes, p.robot_task.rows(), p.robot_task.cols()), "");
    const RouteGap sum = route_gap(p, s.routes, RouteObjective::kSum);
    const RouteGap span = route_gap(p, s.routes, RouteObjective::kMakespan);
    ASSERT_GE(sum.gap, -1e-9);
    ASSERT_GE(span.gap, -1e-9);
    sum_worst = std::max(sum_worst, 1 + sum.gap_ratio);
    sum_mean += 1 + sum.gap_ratio;
    span_mean += 1 + span.gap_ratio;
  }
  std::printf("routes (linear score): sum / optimum mean %.4f worst %.4f, makespan / optimum "
              "mean %.4f over 60 instances\n",
              sum_mean / 60, sum_worst, span_mean / 60);
}

TEST(Cbba, RegisteredWithItsParameters) {
  AllocatorRegistry reg;
  ASSERT_NE(reg.find("cbba"), nullptr);
  EXPECT_EQ(kind_of(*reg.find("cbba")), "centralized");
  EXPECT_NO_THROW(reg.make("cbba", {{"score", "exp"}, {"scale", "3"}, {"c_max", "20"}}));
  EXPECT_THROW(reg.make("cbba", {{"score", "log"}}), std::invalid_argument);
  EXPECT_THROW(reg.make("cbba", {{"scale", "0"}}), std::invalid_argument);
  EXPECT_THROW(reg.make("cbba", {{"bundle_length", "-1"}}), std::invalid_argument);
  EXPECT_THROW(reg.make("cbba", {{"epsilon", "1"}}), std::invalid_argument);
  try {  // longer bundles are routes: it says where they run
    reg.make("cbba", {{"bundle_length", "2"}});
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("plans routes"), std::string::npos) << e.what();
  }
  // Routes through the registry: unlimited bundles place every task.
  Rng rng(2306);
  const RouteProblem p = testing::random_route_problem(rng, 3, 7);
  const RouteSolution s = reg.make_routes("cbba", {{"bundle_length", "0"}})->solve(p);
  EXPECT_EQ(route_problem_of(s.routes, 3, 7), "");
  EXPECT_GT(s.rounds, 0);
  EXPECT_EQ(s.messages, static_cast<long long>(s.rounds) * 3 * 2);  // full graph: n(n-1)
  // Bundles of one as a route allocator: one task each, the others wait.
  const RouteSolution one = reg.make_routes("cbba")->solve(p);
  for (const auto& r : one.routes) EXPECT_EQ(r.size(), 1u);
}

}  // namespace
}  // namespace garcia::alloc
