// Time-extended allocation: a robot may hold an ordered list of tasks (a route) instead of one
// target. A route allocator sees, at one decision round, the travel cost from every robot to
// every open task and between every pair of open tasks, and gives each robot its route.
// Every robot gathers the same robot-to-task matrix (the PREF exchange) and computes the same
// task-to-task matrix from the shared map, so the same solver gives every robot the same
// routes, as for the one-target allocators.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "alloc/allocator.h"
#include "alloc/cost_matrix.h"

namespace garcia::alloc {

// Per robot (row order), the open tasks (column indices) it drives to, in order.
using Routes = std::vector<std::vector<int>>;

// One round's problem.
struct RouteProblem {
  CostMatrix robot_task;  // n robots x m tasks: travel from the robot's pose to the task
  CostMatrix task_task;   // m x m: travel from task a (row) to task b (column); diagonal 0
};

// The two objectives of a set of routes, in the units of the costs (metres of travel).
enum class RouteObjective {
  kSum,       // sum over robots of the route length (minisum)
  kMakespan,  // the longest route (minimax)
};

// What a route solve produced.
struct RouteSolution {
  Routes routes;           // per robot, its tasks in driving order (may be empty)
  int rounds = 0;          // auction rounds (one per task sold), 0 for one-pass solvers
  long long messages = 0;  // robot-to-robot messages those rounds would take
};

// A time-extended solver: every open task is placed on exactly one robot's route.
class RouteAllocator {
 public:
  virtual ~RouteAllocator() = default;
  virtual RouteSolution solve(const RouteProblem& problem) = 0;  // throws on NaN or bad sizes
};

// Throws std::invalid_argument naming the problem when the sizes disagree (task_task not m x
// m, fewer than one robot) or an entry is NaN/inf.
void check_route_problem(const RouteProblem& problem);
// Length of robot `robot`'s route: robot_task to the first task, then task_task between
// consecutive ones. 0 for an empty route.
double route_length(const RouteProblem& problem, int robot, const std::vector<int>& route);
// The objective over all routes.
double routes_cost(const RouteProblem& problem, const Routes& routes, RouteObjective objective);
// Why `routes` is not a partition of the m tasks over the n robots ("" when it is): e.g.
// "task 3 is on the routes of robots 0 and 2", "task 5 is on no route".
std::string route_problem_of(const Routes& routes, int robots, int tasks);
// One-target allocators as route allocators: robot i's route is {assignment[i]} (or empty).
// Tasks left over (more tasks than robots) are on no route: the next round places them.
Routes routes_from_assignment(const Assignment& assignment);

// A one-target allocator used as a route allocator: it solves problem.robot_task and each
// robot's route is its one target (routes_from_assignment); rounds and messages carried over.
class AssignmentRouteAllocator : public RouteAllocator {
 public:
  explicit AssignmentRouteAllocator(std::unique_ptr<Allocator> one_target)
      : one_target_(std::move(one_target)) {}
  RouteSolution solve(const RouteProblem& problem) override;  // checks the problem first

 private:
  std::unique_ptr<Allocator> one_target_;  // the wrapped solver
};

}  // namespace garcia::alloc
