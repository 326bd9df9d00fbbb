#include "alloc/route_optimum.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <limits>

#include "alloc/greedy_online.h"
#include "alloc/ssi_auction.h"
#include "route_instances.h"

namespace garcia::alloc {
namespace {

using testing::line_problem;
constexpr double kInf = std::numeric_limits<double>::infinity();

// The second solver, written apart from the exhaustive search: a dynamic program over subsets
// of tasks. open[r][S][j]: the shortest path from robot r's start through every task of S,
// ending at task j (in S). path[r][S] = min over j. Then robots take disjoint subsets one by
// one: best[r][S] = min over T subset of S of combine(best[r-1][S \ T], path[r][T]).
double dp_optimum(const RouteProblem& p, RouteObjective objective) {
  const int n = p.robot_task.rows(), m = p.robot_task.cols();
  const int full = (1 << m) - 1;
  auto combine = [objective](double a, double b) {
    return objective == RouteObjective::kSum ? a + b : std::max(a, b);
  };
  std::vector<std::vector<double>> path(static_cast<std::size_t>(n),
                                        std::vector<double>(static_cast<std::size_t>(full + 1)));
  for (int r = 0; r < n; ++r) {
    std::vector<std::vector<double>> open(static_cast<std::size_t>(full + 1),
                                          std::vector<double>(static_cast<std::size_t>(m), kInf));
    for (int j = 0; j < m; ++j) open[static_cast<std::size_t>(1 << j)][j] = p.robot_task.at(r, j);
    for (int s = 1; s <= full; ++s)
      for (int j = 0; j < m; ++j) {
        if (!(s & (1 << j)) || open[s][j] == kInf) continue;
        for (int k = 0; k < m; ++k)
          if (!(s & (1 << k))) {
            double& next = open[static_cast<std::size_t>(s | (1 << k))][k];
            next = std::min(next, open[s][j] + p.task_task.at(j, k));
          }
      }
    path[r][0] = 0;
    for (int s = 1; s <= full; ++s) path[r][s] = *std::min_element(open[s].begin(), open[s].end());
  }
  std::vector<double> best = path[0];
  for (int r = 1; r < n; ++r) {
    std::vector<double> next(static_cast<std::size_t>(full + 1), kInf);
    for (int s = 0; s <= full; ++s)
      for (int t = s;; t = (t - 1) & s) {  // every subset t of s, s itself down to 0
        next[s] = std::min(next[s], combine(best[s ^ t], path[r][t]));
        if (t == 0) break;
      }
    best = next;
  }
  return best[full];
}

TEST(RouteOptimum, AgreesWithASubsetDynamicProgramOn50RandomInstances) {
  Rng rng(1208);
  for (int k = 0; k < 50; ++k) {
    const int n = static_cast<int>(rng.uniform_int(1, kOptimumMaxRobots));
    const int m = static_cast<int>(rng.uniform_int(0, kOptimumMaxTasks));
    const RouteProblem p = testing::random_route_problem(rng, n, m, 10, k % 2 == 0);
    for (RouteObjective obj : {RouteObjective::kSum, RouteObjective::kMakespan}) {
      const RouteOptimum opt = optimal_routes(p, obj);
      const double dp = dp_optimum(p, obj);
      ASSERT_NEAR(opt.cost, dp, 1e-9) << "instance " << k << " n=" << n << " m=" << m;
      ASSERT_EQ(route_problem_of(opt.routes, n, m), "") << "instance " << k;
      EXPECT_NEAR(routes_cost(p, opt.routes, obj), opt.cost, 1e-9);
      // The allocators are never better than the optimum of the objective.
      for (const Routes& r :
           {SsiAuctionAllocator().solve(p).routes, GreedyOnlineAllocator().solve(p).routes}) {
        const RouteGap g = route_gap(p, r, obj);
        EXPECT_GE(g.gap, -1e-9) << "instance " << k;
        EXPECT_NEAR(g.optimum, dp, 1e-9);
        EXPECT_NEAR(g.cost, routes_cost(p, r, obj), 1e-12);
      }
    }
  }
}

TEST(RouteOptimum, HandWorkedCasesWhereTheAllocatorsAreOptimal) {
  // Robots at 0 and 10, tasks at 1, 2, 9: each robot keeps its side.
  const RouteProblem a = line_problem({0, 10}, {1, 2, 9});
  EXPECT_DOUBLE_EQ(optimal_routes(a, RouteObjective::kSum).cost, 3);
  EXPECT_DOUBLE_EQ(optimal_routes(a, RouteObjective::kMakespan).cost, 2);
  const RouteGap ssi = route_gap(a, SsiAuctionAllocator().solve(a).routes, RouteObjective::kSum);
  EXPECT_DOUBLE_EQ(ssi.gap, 0);
  EXPECT_DOUBLE_EQ(ssi.gap_ratio, 0);
  // Robots at 0 and 10, tasks at 1, 3, 9, 12: sum 3 + 4 = 7, makespan 4 (hand-worked in
  // greedy_online_test.cc); greedy-online reaches both, ssi-auction the sum.
  const RouteProblem b = line_problem({0, 10}, {1, 3, 9, 12});
  EXPECT_DOUBLE_EQ(optimal_routes(b, RouteObjective::kSum).cost, 7);
  EXPECT_DOUBLE_EQ(optimal_routes(b, RouteObjective::kMakespan).cost, 4);
  const Routes online = GreedyOnlineAllocator().solve(b).routes;
  EXPECT_DOUBLE_EQ(route_gap(b, online, RouteObjective::kSum).gap, 0);
  EXPECT_DOUBLE_EQ(route_gap(b, online, RouteObjective::kMakespan).gap, 0);
  EXPECT_DOUBLE_EQ(route_gap(b, SsiAuctionAllocator().solve(b).routes, RouteObjective::kSum).gap,
                   0);
}

TEST(RouteOptimum, TheTwoObjectivesCanWantDifferentPlans) {
  // Robots at 0 and 3, tasks at 1 and 2: the sum is 2 either way, the makespan 1 only when
  // each robot takes the task next to it.
  const RouteProblem p = line_problem({0, 3}, {1, 2});
  EXPECT_DOUBLE_EQ(optimal_routes(p, RouteObjective::kSum).cost, 2);
  const RouteOptimum mk = optimal_routes(p, RouteObjective::kMakespan);
  EXPECT_DOUBLE_EQ(mk.cost, 1);
  EXPECT_EQ(mk.routes, (Routes{{0}, {1}}));
  // A plan with one robot driving both: sum gap 0, makespan gap 1 (ratio 1).
  const RouteGap g = route_gap(p, {{0, 1}, {}}, RouteObjective::kMakespan);
  EXPECT_DOUBLE_EQ(g.cost, 2);
  EXPECT_DOUBLE_EQ(g.gap, 1);
  EXPECT_DOUBLE_EQ(g.gap_ratio, 1);
  EXPECT_DOUBLE_EQ(route_gap(p, {{0, 1}, {}}, RouteObjective::kSum).gap, 0);
}

TEST(RouteOptimum, RefusesBeyondItsLimitsAndBadPlans) {
  Rng rng(3);
  try {
    optimal_routes(testing::random_route_problem(rng, 4, 2), RouteObjective::kSum);
    FAIL() << "4 robots accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("limited to 3 robots and 8 tasks; this problem has 4 "
                                         "robots and 2 tasks"),
              std::string::npos)
        << e.what();
  }
  EXPECT_THROW(optimal_routes(testing::random_route_problem(rng, 1, 9), RouteObjective::kMakespan),
               std::invalid_argument);
  const RouteProblem p = line_problem({0, 3}, {1, 2});
  EXPECT_THROW(route_gap(p, {{0}, {}}, RouteObjective::kSum), std::invalid_argument);  // task 1
  EXPECT_THROW(
      optimal_routes(RouteProblem{CostMatrix(1, 2), CostMatrix(1, 1)}, RouteObjective::kSum),
      std::invalid_argument);
  // The edge of the limits is searched: 3 robots, 8 tasks.
  const RouteProblem edge = testing::random_route_problem(rng, 3, 8);
  EXPECT_NEAR(optimal_routes(edge, RouteObjective::kSum).cost,
              dp_optimum(edge, RouteObjective::kSum), 1e-9);
}

}  // namespace
}  // namespace garcia::alloc
