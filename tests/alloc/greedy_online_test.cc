#include "alloc/greedy_online.h"

#include <gtest/gtest.h>

#include "alloc/greedy.h"
#include "route_instances.h"

namespace garcia::alloc {
namespace {

using testing::line_problem;

TEST(GreedyOnline, HandWorkedIdleRobotsTakeTheNearestTask) {
  // Robots at 0 and 10, tasks at 1, 3, 9, 12. At length 0 both are idle: robot 0 -> task 0
  // (1) ties robot 1 -> task 2 (1), the lower row first; then robot 1, still idle at 0, takes
  // task 2. Both idle at 1: robot 0 (at 1) -> task 1 costs 2, robot 1 (at 9) -> task 3 costs
  // 3: robot 0 takes task 1 and is idle at 3; robot 1, idle at 1, takes task 3.
  const RouteSolution s = GreedyOnlineAllocator().solve(line_problem({0, 10}, {1, 3, 9, 12}));
  EXPECT_EQ(s.routes, (Routes{{0, 1}, {2, 3}}));
  EXPECT_EQ(s.rounds, 0);
  EXPECT_EQ(s.messages, 0);
}

TEST(GreedyOnline, TheRobotIdleFirstChoosesEvenIfAnotherIsCloser) {
  // Robots at 0 and 4, tasks at 5 and 9. Robot 1 takes task 0 (1) and is idle at 1 while
  // robot 0 is still idle at 0: robot 0 takes the task at 9 (9) though robot 1 is 4 from it.
  const RouteSolution s = GreedyOnlineAllocator().solve(line_problem({0, 4}, {5, 9}));
  EXPECT_EQ(s.routes, (Routes{{1}, {0}}));
  // Robots at 0 and 4, tasks at 5, 6, 30: robot 1 takes 5 (1), robot 0 (idle at 0) takes 6
  // (6); robot 1 is idle at 1, before robot 0 at 6, and takes 30 from 5 (25).
  EXPECT_EQ(GreedyOnlineAllocator().solve(line_problem({0, 4}, {5, 6, 30})).routes,
            (Routes{{1}, {0, 2}}));
}

TEST(GreedyOnline, StartsAsTheOneTargetGreedyAndPlacesEveryTask) {
  Rng rng(1212);
  for (int t = 0; t < 200; ++t) {
    const int n = static_cast<int>(rng.uniform_int(1, 10));
    const int m = static_cast<int>(rng.uniform_int(0, 30));
    const RouteProblem p = testing::random_route_problem(rng, n, m, 20);  // costs > 0
    const RouteSolution s = GreedyOnlineAllocator().solve(p);
    ASSERT_EQ(route_problem_of(s.routes, n, m), "") << "instance " << t;
    // Every robot is idle at 0 until it takes its first task, so the first tasks are what
    // the one-target greedy gives on the robot-to-task costs.
    const Assignment first = greedy_assignment(p.robot_task);
    for (int i = 0; i < n; ++i) {
      const auto& r = s.routes[static_cast<std::size_t>(i)];
      EXPECT_EQ(r.empty() ? -1 : r.front(), first[static_cast<std::size_t>(i)])
          << "instance " << t << " robot " << i;
    }
  }
}

TEST(GreedyOnline, BadProblemsAreRefused) {
  EXPECT_THROW(GreedyOnlineAllocator().solve(RouteProblem{CostMatrix(1, 2), CostMatrix(1, 2)}),
               std::invalid_argument);
}

}  // namespace
}  // namespace garcia::alloc
