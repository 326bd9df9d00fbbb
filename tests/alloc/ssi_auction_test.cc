#include "alloc/ssi_auction.h"

#include <gtest/gtest.h>

#include "route_instances.h"

namespace garcia::alloc {
namespace {

using testing::line_problem;

TEST(SsiAuction, InsertionTakesTheCheapestPlaceInTheRoute) {
  // Robot at 0 driving 2 then 10: a task at 6 costs 8 in front, 0 in between, 4 at the end.
  const RouteProblem p = line_problem({0}, {2, 10, 6});
  const Insertion mid = best_insertion(p, 0, {0, 1}, 2);
  EXPECT_EQ(mid.position, 1);
  EXPECT_DOUBLE_EQ(mid.added, 0);
  // Driving 10 only: a task at 6 first adds 6 + 4 - 10 = 0, at the end 4.
  const Insertion front = best_insertion(p, 0, {1}, 2);
  EXPECT_EQ(front.position, 0);
  EXPECT_DOUBLE_EQ(front.added, 0);
  const Insertion empty = best_insertion(p, 0, {}, 1);
  EXPECT_EQ(empty.position, 0);
  EXPECT_DOUBLE_EQ(empty.added, 10);
  // Driving 2 then 6: a task at 10 goes last (adds 4; in between it would add 8).
  const Insertion end = best_insertion(p, 0, {0, 2}, 1);
  EXPECT_EQ(end.position, 2);
  EXPECT_DOUBLE_EQ(end.added, 4);
}

TEST(SsiAuction, HandWorkedAuctionWithTieBreaks) {
  // Robots at 0 and 10, tasks at 1, 2, 9. Round 1: robot 0's bid 1 for task 0 ties robot 1's
  // bid 1 for task 2; the lower row wins. Round 2: robot 0 bids 1 for task 1 (after task 0),
  // tying robot 1's 1 for task 2 again; robot 0 wins. Round 3: robot 1 takes task 2.
  const RouteProblem p = line_problem({0, 10}, {1, 2, 9});
  const RouteSolution s = SsiAuctionAllocator().solve(p);
  EXPECT_EQ(s.routes, (Routes{{0, 1}, {2}}));
  EXPECT_EQ(s.rounds, 3);
  EXPECT_EQ(s.messages, 3 * 2 * 1);
  // Two robots on the same spot: every tie goes to row 0 until its route makes it dearer.
  const RouteSolution t = SsiAuctionAllocator().solve(line_problem({0, 0}, {-1, 1}));
  EXPECT_EQ(t.routes, (Routes{{0}, {1}}));  // robot 0 bids 2 more for task 1, robot 1 bids 1
}

TEST(SsiAuction, TasksSoldInsideARouteReorderIt) {
  // One robot at 0; tasks at 10, 3, 6. Sold 3 first (bid 3), then 6 after it (3), then 10
  // last (4): the route is driven 3, 6, 10 whatever the task order.
  const RouteSolution s = SsiAuctionAllocator().solve(line_problem({0}, {10, 3, 6}));
  EXPECT_EQ(s.routes, (Routes{{1, 2, 0}}));
  EXPECT_EQ(s.messages, 0);  // a team of one sends nothing
  // Robot at 5, tasks at 6 then 0 (bids 1, then 6 after it vs 5 + 6 - 1 = 10 in front).
  EXPECT_EQ(SsiAuctionAllocator().solve(line_problem({5}, {6, 0})).routes, (Routes{{0, 1}}));
  // Robot at 5 driving 0 first (bid 5 < 6 for the task at 11): 11 goes last (adds 11).
  EXPECT_EQ(SsiAuctionAllocator().solve(line_problem({5}, {11, 0})).routes, (Routes{{1, 0}}));
}

TEST(SsiAuction, EveryTaskIsSoldOnceOneRoundEach) {
  Rng rng(612);
  for (int t = 0; t < 200; ++t) {
    const int n = static_cast<int>(rng.uniform_int(1, 10));
    const int m = static_cast<int>(rng.uniform_int(0, 30));
    const RouteProblem p = testing::random_route_problem(rng, n, m, 20);
    const RouteSolution s = SsiAuctionAllocator().solve(p);
    ASSERT_EQ(route_problem_of(s.routes, n, m), "") << "instance " << t;
    EXPECT_EQ(s.rounds, m);
    EXPECT_EQ(s.messages, static_cast<long long>(m) * n * (n - 1));
  }
}

TEST(SsiAuction, BadProblemsAreRefused) {
  EXPECT_THROW(SsiAuctionAllocator().solve(RouteProblem{CostMatrix(2, 3), CostMatrix(2, 2)}),
               std::invalid_argument);
  EXPECT_THROW(SsiAuctionAllocator().solve(RouteProblem{CostMatrix(0, 0), CostMatrix(0, 0)}),
               std::invalid_argument);
}

}  // namespace
}  // namespace garcia::alloc
