#include "alloc/routes.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "alloc/hungarian.h"
#include "alloc/registry.h"
#include "route_instances.h"

namespace garcia::alloc {
namespace {

using testing::line_problem;

std::string message_of(const RouteProblem& p) {
  try {
    check_route_problem(p);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

TEST(Routes, ProblemChecksSizesAndFiniteness) {
  const RouteProblem ok = line_problem({0, 10}, {1, 2, 9});
  EXPECT_EQ(message_of(ok), "");
  EXPECT_EQ(message_of(line_problem({0}, {})), "");  // no tasks is a problem too
  EXPECT_NE(message_of(RouteProblem{CostMatrix(0, 2), CostMatrix(2, 2)}).find("one robot"),
            std::string::npos);
  EXPECT_NE(message_of(RouteProblem{CostMatrix(2, 3), CostMatrix(3, 2)})
                .find("3 x 3 task-to-task matrix, got 3 x 2"),
            std::string::npos);
  RouteProblem nan = ok;
  nan.robot_task.at(1, 2) = std::nan("");
  EXPECT_NE(message_of(nan).find("robot 1 to target 2"), std::string::npos);
  RouteProblem inf = ok;
  inf.task_task.at(2, 0) = std::numeric_limits<double>::infinity();
  EXPECT_NE(message_of(inf).find("from task 2 to task 0"), std::string::npos);
}

TEST(Routes, LengthIsTheDriveToTheFirstTaskThenBetweenTasks) {
  const RouteProblem p = line_problem({0, 10}, {1, 2, 9});
  EXPECT_DOUBLE_EQ(route_length(p, 0, {}), 0);
  EXPECT_DOUBLE_EQ(route_length(p, 0, {0, 1}), 1 + 1);
  EXPECT_DOUBLE_EQ(route_length(p, 0, {1, 0, 2}), 2 + 1 + 8);
  EXPECT_DOUBLE_EQ(route_length(p, 1, {2, 0}), 1 + 8);
  EXPECT_THROW(route_length(p, 2, {0}), std::invalid_argument);   // no robot 2
  EXPECT_THROW(route_length(p, 0, {3}), std::invalid_argument);   // no task 3
  EXPECT_THROW(route_length(p, 0, {-1}), std::invalid_argument);  // not a task
}

TEST(Routes, CostIsTheSumOrTheLongestRoute) {
  const RouteProblem p = line_problem({0, 10}, {1, 2, 9});
  const Routes r = {{0, 1}, {2}};
  EXPECT_DOUBLE_EQ(routes_cost(p, r, RouteObjective::kSum), 2 + 1);
  EXPECT_DOUBLE_EQ(routes_cost(p, r, RouteObjective::kMakespan), 2);
  EXPECT_DOUBLE_EQ(routes_cost(p, {{}, {2, 1, 0}}, RouteObjective::kMakespan), 1 + 7 + 1);
  EXPECT_DOUBLE_EQ(routes_cost(p, {{}, {}}, RouteObjective::kSum), 0);
  EXPECT_THROW(routes_cost(p, {{0, 1, 2}}, RouteObjective::kSum), std::invalid_argument);
}

TEST(Routes, ProblemOfSaysWhyRoutesAreNoPartition) {
  EXPECT_EQ(route_problem_of({{0, 1}, {2}}, 2, 3), "");
  EXPECT_EQ(route_problem_of({{}, {}}, 2, 0), "");
  EXPECT_EQ(route_problem_of({{3}, {}, {0, 3}}, 3, 6), "task 3 is on the routes of robots 0 and 2");
  EXPECT_EQ(route_problem_of({{1, 0, 1}}, 1, 2), "task 1 is twice on the route of robot 0");
  EXPECT_EQ(route_problem_of({{0, 1}, {2}}, 2, 6), "task 3 is on no route");
  EXPECT_EQ(route_problem_of({{0, 7}, {}}, 2, 3), "robot 0's route names task 7, outside 0..2");
  EXPECT_EQ(route_problem_of({{0, 1, 2}}, 2, 3), "1 routes for 2 robots");
}

TEST(Routes, OneTargetAssignmentsBecomeOneTaskRoutes) {
  EXPECT_EQ(routes_from_assignment({2, -1, 0}), (Routes{{2}, {}, {0}}));
  EXPECT_EQ(routes_from_assignment({}), Routes{});
}

TEST(Routes, OneTargetAllocatorsRunAsRouteAllocators) {
  const RouteProblem p = line_problem({0, 10}, {1, 2, 9, 12});
  AssignmentRouteAllocator adapter(std::make_unique<HungarianAllocator>());
  const RouteSolution s = adapter.solve(p);
  EXPECT_EQ(s.routes, routes_from_assignment(HungarianAllocator().solve(p.robot_task).assignment));
  EXPECT_EQ(s.routes, (Routes{{0}, {2}}));  // tasks 1 and 3 wait for the next round
  EXPECT_EQ(route_problem_of(s.routes, 2, 4), "task 1 is on no route");
  EXPECT_THROW(adapter.solve(RouteProblem{p.robot_task, CostMatrix(3, 3)}), std::invalid_argument);
}

}  // namespace
}  // namespace garcia::alloc
