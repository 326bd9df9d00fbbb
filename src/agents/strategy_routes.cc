// Every robot computes the same task-to-task costs from the shared targets, with the rule of
// its PREF row, so every robot derives the same routes.
#include "agents/strategy_routes.h"

#include <stdexcept>

#include "agents/pref_costs.h"
#include "core/log.h"

namespace garcia::agents {

RoutesStrategy::RoutesStrategy(const AgentConfig& config,
                               const alloc::AllocatorRegistry& registry) {
  // Route allocators need make_routes (make() refuses them); one instance now, so that bad
  // parameters fail here, not in the middle of a round.
  (void)registry.make_routes(config.allocator, config.allocator_params);
}

void RoutesStrategy::round_began(RobotContext& r) {
  (void)r;
  route_.clear();
  leg_ = 0;
  serve_until_ = 0;
}

alloc::CostMatrix RoutesStrategy::task_costs(RobotContext& r) const {
  const Round& round = r.round();
  const AgentConfig& config = r.config();
  const int m = static_cast<int>(round.targets.size());
  alloc::CostMatrix out(m, m);
  plan::PlanRequest from;
  from.grid = maps::GridSpec{round.map_rows, round.map_cols, config.grid.square};
  // Facing North at every task: the others cannot know how a robot will face there, and
  // every robot must compute the same matrix.
  from.facing = maps::Dir::kN;
  const maps::OccupancyMap* map = config.occupancy.get();
  if (map != nullptr && map->rows == round.map_rows && map->cols == round.map_cols) {
    from.occupancy = map;
  }
  for (int a = 0; a < m; ++a) {
    from.start = round.targets[static_cast<std::size_t>(a)];
    const std::vector<double> row = own_costs(config.costs, r.planner(), from, round.targets);
    for (int b = 0; b < m; ++b) out.at(a, b) = a == b ? 0.0 : row[static_cast<std::size_t>(b)];
  }
  return out;
}

void RoutesStrategy::decide(RobotContext& r, SimNanos now) {
  const alloc::CostMatrix costs = canonical_matrix(r, now);
  Round& round = r.round();
  const std::string& allocator = r.config().allocator;
  auto solver = r.registry().make_routes(allocator, r.config().allocator_params);
  alloc::RouteProblem problem{costs, task_costs(r)};
  for (int a = 0; a < problem.task_task.rows(); ++a) {
    std::vector<double> row;
    for (int b = 0; b < problem.task_task.cols(); ++b) row.push_back(problem.task_task.at(a, b));
    round.rec.task_costs.push_back(std::move(row));
  }
  alloc::RouteSolution s = solver->solve(problem);
  const int n = static_cast<int>(round.rows.size());
  const int m = static_cast<int>(round.targets.size());
  // A route solver that breaks the partition is refused, as a bad one-target answer is.
  std::vector<int> owner(static_cast<std::size_t>(m), -1);
  if (static_cast<int>(s.routes.size()) != n) {
    throw std::runtime_error("allocator '" + allocator + "' gave " +
                             std::to_string(s.routes.size()) + " routes for " + std::to_string(n) +
                             " robots");
  }
  for (int i = 0; i < n; ++i) {
    for (int t : s.routes[static_cast<std::size_t>(i)]) {
      if (t < 0 || t >= m || owner[static_cast<std::size_t>(t)] >= 0) {
        throw std::runtime_error("allocator '" + allocator + "' put task " + std::to_string(t) +
                                 " on two routes or off the task list");
      }
      owner[static_cast<std::size_t>(t)] = i;
    }
  }
  round.rec.assignment.assign(static_cast<std::size_t>(n), -1);  // each robot's first task
  for (int i = 0; i < n; ++i) {
    const auto& route = s.routes[static_cast<std::size_t>(i)];
    if (!route.empty()) round.rec.assignment[static_cast<std::size_t>(i)] = route.front();
  }
  std::string seen;  // every robot logs the same routes: a disagreement shows here
  for (int i = 0; i < n; ++i) {
    seen += " " + round.rows[static_cast<std::size_t>(i)] + ":";
    for (int t : s.routes[static_cast<std::size_t>(i)]) seen += " t" + std::to_string(t);
  }
  GARCIA_LOG(kInfo, "agent") << r.config().address << ": routes" << seen;
  route_ = s.routes.at(static_cast<std::size_t>(round.rec.self_row));
  leg_ = 0;
  round.rec.route = route_;
  round.rec.routes = s.routes;
  round.rec.rounds = s.rounds;
  round.rec.messages = s.messages;
  round.rec.own_target = route_.empty() ? -1 : route_.front();
  act_on_decision(r, "the allocator gave this robot no task", now);
}

bool RoutesStrategy::on_arrival(RobotContext& r, SimNanos now) {
  Round& round = r.round();
  if (leg_ + 1 >= route_.size()) return false;
  // This task's leg ends here (the mission's tracker watches each ended record).
  round.rec.outcome = "arrived";
  round.rec.detail = "task " + std::to_string(leg_ + 1) + " of " + std::to_string(route_.size());
  r.record_leg(round.rec);
  double hold_s = 0;
  const net::Cell here = round.targets.at(static_cast<std::size_t>(round.target));
  for (const TaskService& t : r.config().task_service) {
    if (t.cell == here) hold_s = t.service_s;
  }
  // The next leg: a record of the same decision for the next task, from where it is now.
  ++leg_;
  round.rec.leg = static_cast<int>(leg_);
  round.rec.own_target = route_[leg_];
  round.rec.outcome.clear();
  round.rec.detail.clear();
  round.rec.behaviours.clear();
  round.rec.replans = 0;
  round.rec.motion_end_s = -1;
  round.rec.drive_start_s = -1;
  round.rec.end_cell = kUnsetLocation;
  round.rec.end_dir = net::Dir::kUnknown;
  r.reset_motion();
  if (auto loc = r.location()) round.own = *loc;
  serve_until_ = now + from_seconds(hold_s + kServeMarginS);
  r.set_phase(AgentPhase::kServing);
  return true;
}

void RoutesStrategy::serve(RobotContext& r, SimNanos now) {
  Round& round = r.round();
  if (now < serve_until_) return;
  r.task_served(round.targets.at(static_cast<std::size_t>(round.target)));
  if (!r.location()) {  // odometry left the map at the last task: nowhere to plan from
    r.end_round("failed", "location unknown after a task of the route", now);
    return;
  }
  GARCIA_LOG(kInfo, "agent") << r.config().address << ": route task " << leg_ + 1 << " of "
                             << route_.size();
  r.drive_to(route_[leg_], now);
}

}  // namespace garcia::agents
