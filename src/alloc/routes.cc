#include "alloc/routes.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace garcia::alloc {

namespace {

std::string num(long long v) {
  return std::to_string(v);
}

// Throws unless every index of `route` is a task of the problem.
void check_route_indices(const RouteProblem& p, int robot, const std::vector<int>& route) {
  if (robot < 0 || robot >= p.robot_task.rows())
    throw std::invalid_argument("route of robot " + num(robot) + ": there are " +
                                num(p.robot_task.rows()) + " robots");
  for (int t : route)
    if (t < 0 || t >= p.robot_task.cols())
      throw std::invalid_argument("route of robot " + num(robot) + " names task " + num(t) +
                                  ", outside 0.." + num(p.robot_task.cols() - 1));
}

}  // namespace

void check_route_problem(const RouteProblem& problem) {
  const int n = problem.robot_task.rows(), m = problem.robot_task.cols();
  if (n < 1) throw std::invalid_argument("route problem: at least one robot is needed (got 0)");
  if (problem.task_task.rows() != m || problem.task_task.cols() != m)
    throw std::invalid_argument("route problem: " + num(m) + " tasks need a " + num(m) + " x " +
                                num(m) + " task-to-task matrix, got " +
                                num(problem.task_task.rows()) + " x " +
                                num(problem.task_task.cols()));
  problem.robot_task.check_finite();
  for (int a = 0; a < m; ++a)
    for (int b = 0; b < m; ++b)
      if (!std::isfinite(problem.task_task.at(a, b)))
        throw std::invalid_argument("travel from task " + num(a) + " to task " + num(b) +
                                    " is not a finite number");
}

double route_length(const RouteProblem& problem, int robot, const std::vector<int>& route) {
  check_route_indices(problem, robot, route);
  if (route.empty()) return 0.0;
  double len = problem.robot_task.at(robot, route.front());
  for (std::size_t k = 1; k < route.size(); ++k)
    len += problem.task_task.at(route[k - 1], route[k]);
  return len;
}

double routes_cost(const RouteProblem& problem, const Routes& routes, RouteObjective objective) {
  if (static_cast<int>(routes.size()) != problem.robot_task.rows())
    throw std::invalid_argument("routes: " + num(static_cast<long long>(routes.size())) +
                                " routes for " + num(problem.robot_task.rows()) + " robots");
  double sum = 0, longest = 0;
  for (std::size_t i = 0; i < routes.size(); ++i) {
    const double len = route_length(problem, static_cast<int>(i), routes[i]);
    sum += len;
    longest = std::max(longest, len);
  }
  return objective == RouteObjective::kSum ? sum : longest;
}

std::string route_problem_of(const Routes& routes, int robots, int tasks) {
  if (static_cast<int>(routes.size()) != robots)
    return num(static_cast<long long>(routes.size())) + " routes for " + num(robots) + " robots";
  std::vector<int> holder(static_cast<std::size_t>(std::max(tasks, 0)), -1);
  for (int i = 0; i < robots; ++i) {
    for (int t : routes[static_cast<std::size_t>(i)]) {
      if (t < 0 || t >= tasks)
        return "robot " + num(i) + "'s route names task " + num(t) + ", outside 0.." +
               num(tasks - 1);
      int& h = holder[static_cast<std::size_t>(t)];
      if (h == i) return "task " + num(t) + " is twice on the route of robot " + num(i);
      if (h != -1)
        return "task " + num(t) + " is on the routes of robots " + num(h) + " and " + num(i);
      h = i;
    }
  }
  for (int t = 0; t < tasks; ++t)
    if (holder[static_cast<std::size_t>(t)] == -1) return "task " + num(t) + " is on no route";
  return "";
}

Routes routes_from_assignment(const Assignment& assignment) {
  Routes r(assignment.size());
  for (std::size_t i = 0; i < assignment.size(); ++i)
    if (assignment[i] >= 0) r[i].push_back(assignment[i]);
  return r;
}

RouteSolution AssignmentRouteAllocator::solve(const RouteProblem& problem) {
  check_route_problem(problem);
  const Solution s = one_target_->solve(problem.robot_task);
  RouteSolution out;
  out.routes = routes_from_assignment(s.assignment);
  out.rounds = s.rounds;
  out.messages = s.messages;
  return out;
}

}  // namespace garcia::alloc
