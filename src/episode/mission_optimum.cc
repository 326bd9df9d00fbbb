#include "episode/mission_optimum.h"

#include <stdexcept>

#include "alloc/route_optimum.h"
#include "episode/mission_json.h"

namespace garcia::episode {

namespace {

RouteGapOut gap_out(const alloc::RouteGap& g) {
  return RouteGapOut{g.cost, g.optimum, g.gap, g.gap_ratio};
}

}  // namespace

std::optional<MissionOptimumOut> mission_optimum(const Scenario& s,
                                                 const std::vector<agents::AgentResult>& agents) {
  const int n = static_cast<int>(s.robots.size());
  const int m = static_cast<int>(s.targets.size());
  if (s.mission.replan == Replan::kNone || n > alloc::kOptimumMaxRobots ||
      m > alloc::kOptimumMaxTasks || agents.empty() || agents[0].decisions.empty()) {
    return std::nullopt;
  }
  for (std::size_t j = 0; j < s.targets.size(); ++j) {
    if (timing_of(s, j).appear_s > 0) return std::nullopt;
  }
  const agents::DecisionRecord& d = agents[0].decisions.front();
  // The whole team and every target in the first round, routes decided.
  if (static_cast<int>(d.targets.size()) != m || static_cast<int>(d.routes.size()) != n ||
      static_cast<int>(d.costs.size()) != n || static_cast<int>(d.task_costs.size()) != m) {
    return std::nullopt;
  }
  if (!alloc::route_problem_of(d.routes, n, m).empty()) return std::nullopt;
  try {
    alloc::RouteProblem p{alloc::CostMatrix::from_rows(d.costs),
                          alloc::CostMatrix::from_rows(d.task_costs)};
    MissionOptimumOut out;
    out.sum = gap_out(alloc::route_gap(p, d.routes, alloc::RouteObjective::kSum));
    out.makespan = gap_out(alloc::route_gap(p, d.routes, alloc::RouteObjective::kMakespan));
    return out;
  } catch (const std::invalid_argument&) {
    return std::nullopt;  // a matrix that is not a route problem: no comparison
  }
}

}  // namespace garcia::episode
