#include "agents/pref_costs.h"

#include <stdexcept>

#include "alloc/costs.h"

namespace garcia::agents {

std::vector<std::string> cost_names() {
  return {kEuclideanCosts, kPathCosts};
}

bool is_cost_name(std::string_view name) {
  return name == kEuclideanCosts || name == kPathCosts;
}

std::vector<double> own_costs(std::string_view costs, const plan::Planner& planner,
                              const plan::PlanRequest& from, const std::vector<net::Cell>& targets) {
  std::vector<double> out;
  out.reserve(targets.size());
  if (costs == kEuclideanCosts) {
    for (const net::Cell& t : targets) out.push_back(alloc::cell_distance(from.start, t));
    return out;
  }
  if (costs != kPathCosts) {
    throw std::invalid_argument("unknown costs '" + std::string(costs) +
                                "'; choose euclidean or path");
  }
  for (const net::Cell& t : targets) {
    plan::PlanRequest r = from;
    r.target = t;
    const plan::Plan plan = planner.plan(r);
    out.push_back(plan.reachable ? plan::path_cost_m(plan) : kUnreachableCostM);
  }
  return out;
}

}  // namespace garcia::agents
