// AgentCore: routes in a mission (docs/missions.md, "Routes"). A route allocator (or a
// one-target allocator through the adapter) gives each robot an ordered list of tasks; the
// robot drives it task by task, holding each task's cell for its service time. Every robot
// computes the same task-to-task costs from the shared targets, with the rule of its PREF row.
#include <stdexcept>

#include "agents/agent_core_internal.h"
#include "agents/pref_costs.h"
#include "core/log.h"

namespace garcia::agents {

alloc::CostMatrix AgentCore::task_costs() const {
  const Round& r = *round_;
  const int m = static_cast<int>(r.targets.size());
  alloc::CostMatrix out(m, m);
  plan::PlanRequest from;
  from.grid = maps::GridSpec{r.map_rows, r.map_cols, config_.grid.square};
  // Facing North at every task: the others cannot know how a robot will face there, and
  // every robot must compute the same matrix.
  from.facing = net::Dir::kN;
  const maps::OccupancyMap* map = config_.occupancy.get();
  if (map != nullptr && map->rows == r.map_rows && map->cols == r.map_cols) from.occupancy = map;
  for (int a = 0; a < m; ++a) {
    from.start = r.targets[static_cast<std::size_t>(a)];
    const std::vector<double> row = own_costs(config_.costs, *planner_, from, r.targets);
    for (int b = 0; b < m; ++b) out.at(a, b) = a == b ? 0.0 : row[static_cast<std::size_t>(b)];
  }
  return out;
}

void AgentCore::decide_routes(const alloc::CostMatrix& costs, SimNanos now) {
  Round& r = *round_;
  auto solver = registry_.make_routes(config_.allocator, config_.allocator_params);
  alloc::RouteProblem problem{costs, task_costs()};
  for (int a = 0; a < problem.task_task.rows(); ++a) {
    std::vector<double> row;
    for (int b = 0; b < problem.task_task.cols(); ++b) row.push_back(problem.task_task.at(a, b));
    r.rec.task_costs.push_back(std::move(row));
  }
  alloc::RouteSolution s = solver->solve(problem);
  const int n = static_cast<int>(r.rows.size());
  const int m = static_cast<int>(r.targets.size());
  // A route solver that breaks the partition is refused, as a bad one-target answer is.
  std::vector<int> owner(static_cast<std::size_t>(m), -1);
  if (static_cast<int>(s.routes.size()) != n) {
    throw std::runtime_error("allocator '" + config_.allocator + "' gave " +
                             std::to_string(s.routes.size()) + " routes for " + std::to_string(n) +
                             " robots");
  }
  for (int i = 0; i < n; ++i) {
    for (int t : s.routes[static_cast<std::size_t>(i)]) {
      if (t < 0 || t >= m || owner[static_cast<std::size_t>(t)] >= 0) {
        throw std::runtime_error("allocator '" + config_.allocator + "' put task " +
                                 std::to_string(t) + " on two routes or off the task list");
      }
      owner[static_cast<std::size_t>(t)] = i;
    }
  }
  r.rec.assignment.assign(static_cast<std::size_t>(n), -1);  // each robot's first task
  for (int i = 0; i < n; ++i) {
    const auto& route = s.routes[static_cast<std::size_t>(i)];
    if (!route.empty()) r.rec.assignment[static_cast<std::size_t>(i)] = route.front();
  }
  std::string seen;  // every robot logs the same routes: a disagreement shows here
  for (int i = 0; i < n; ++i) {
    seen += " " + r.rows[static_cast<std::size_t>(i)] + ":";
    for (int t : s.routes[static_cast<std::size_t>(i)]) seen += " t" + std::to_string(t);
  }
  GARCIA_LOG(kInfo, "agent") << config_.address << ": routes" << seen;
  r.route = s.routes.at(static_cast<std::size_t>(r.rec.self_row));
  r.leg = 0;
  r.rec.route = r.route;
  r.rec.routes = s.routes;
  r.rec.rounds = s.rounds;
  r.rec.messages = s.messages;
  r.rec.own_target = r.route.empty() ? -1 : r.route.front();
  r.rec.decided_s = to_seconds(now);
  r.stamp_decided();
  if (r.rec.own_target < 0) {
    end_round("no-target", "the allocator gave this robot no task", now);
    return;
  }
  start_motion(r.rec.own_target, now);
}

bool AgentCore::next_leg(SimNanos now) {
  Round& r = *round_;
  if (r.leg + 1 >= r.route.size()) return false;
  // This task's leg ends here (the mission's tracker watches each ended record).
  r.rec.outcome = "arrived";
  r.rec.detail = "task " + std::to_string(r.leg + 1) + " of " + std::to_string(r.route.size());
  result_.decisions.push_back(r.rec);
  double hold_s = 0;
  const net::Cell here = r.targets.at(static_cast<std::size_t>(r.target));
  for (const TaskService& t : config_.task_service) {
    if (t.cell == here) hold_s = t.service_s;
  }
  // The next leg: a record of the same decision for the next task, from where it is now.
  ++r.leg;
  r.rec.leg = static_cast<int>(r.leg);
  r.rec.own_target = r.route[r.leg];
  r.rec.outcome.clear();
  r.rec.detail.clear();
  r.rec.behaviours.clear();
  r.rec.replans = 0;
  r.rec.motion_end_s = -1;
  r.rec.drive_start_s = -1;
  r.rec.end_cell = kUnsetLocation;
  r.rec.end_dir = net::Dir::kUnknown;
  r.motion = MotionState{};
  r.behaviour_ids.clear();
  if (loc_) r.own = *loc_;
  r.serve_until = now + from_seconds(hold_s + kServeMarginS);
  phase_ = AgentPhase::kServing;
  return true;
}

void AgentCore::serve_on(SimNanos now) {
  Round& r = *round_;
  if (now < r.serve_until) return;
  if (config_.autonomous) announce_done(r.targets.at(static_cast<std::size_t>(r.target)));
  if (!loc_) {  // odometry left the map at the last task: nowhere to plan from
    end_round("failed", "location unknown after a task of the route", now);
    return;
  }
  GARCIA_LOG(kInfo, "agent") << config_.address << ": route task " << r.leg + 1 << " of "
                             << r.route.size();
  start_motion(r.route[r.leg], now);
}

}  // namespace garcia::agents
