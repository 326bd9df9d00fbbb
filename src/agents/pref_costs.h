// A robot's own costs to the targets of a decision, the values of its PREF (docs/motion.md,
// "Costs"): "euclidean", the thesis's straight-line cell distance (DetermineOwnInitialPrefs), or
// "path", the wheel travel of its planner's plan there (metres moved + pivots' wheel travel,
// path_cost_m) on its occupancy map. The tie-break is added by the caller, as before.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "net/message.h"
#include "plan/planner.h"

namespace garcia::agents {

inline constexpr const char* kEuclideanCosts = "euclidean";  // AgentConfig::costs: the thesis's
inline constexpr const char* kPathCosts = "path";            // AgentConfig::costs: the planner's
// The path cost of a target no path reaches (finite, so it travels in a PREF and any allocator
// can rank it): far more than any path on a 100 x 100 map of 0.5 m cells.
inline constexpr double kUnreachableCostM = 1e6;

std::vector<std::string> cost_names();  // "euclidean", "path"
bool is_cost_name(std::string_view name);

// The costs from `from` (its grid, start, facing, occupancy, avoid; its target is ignored) to
// each target: "euclidean" in cells, "path" in metres (kUnreachableCostM where the plan is
// unreachable). Throws std::invalid_argument for another `costs`, or when the planner throws.
std::vector<double> own_costs(std::string_view costs, const plan::Planner& planner,
                              const plan::PlanRequest& from, const std::vector<net::Cell>& targets);

}  // namespace garcia::agents
