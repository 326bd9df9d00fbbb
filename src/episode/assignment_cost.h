// Assignment quality for result.json: the summed start-to-target cost (metres) of the assignment
// as run, of the optimal assignment on the same matrix, and the gap; and the validity /
// agreement checks. The matrix is the one the robots ranked by (allocator.costs): straight-line
// distances between cell centres, or the scenario planner's path costs.
#pragma once

#include <optional>
#include <vector>

#include "maps/occupancy.h"
#include "episode/result.h"
#include "episode/scenario.h"
#include "maps/grid.h"

namespace garcia::episode {

using TargetChoice = std::optional<int>;  // a robot's target index, or none

// Robots x targets distances in metres: cell distance x square (what every robot ranks by).
std::vector<std::vector<double>> distance_matrix_m(const Scenario& s, const maps::GridSpec& grid);
// Robots x targets path costs in metres (agents::path_cost_m; agents::kUnreachableCostM where no
// path): s.planner's plan from each robot's start cell and facing, on `occupancy` (may be null).
// s.planner "auto" is chosen on `occupancy` (planner_choice.h). Throws std::invalid_argument for
// an unknown planner.
std::vector<std::vector<double>> path_matrix_m(const Scenario& s, const maps::GridSpec& grid,
                                               const maps::OccupancyMap* occupancy);
// distance_matrix_m or path_matrix_m, as s.allocator.costs says.
std::vector<std::vector<double>> cost_matrix_m(const Scenario& s, const maps::GridSpec& grid,
                                               const maps::OccupancyMap* occupancy);
// Chosen vs optimal (linear sum assignment) on cost_matrix_m.
CostOut assignment_cost(const Scenario& s, const maps::GridSpec& grid,
                        const std::vector<TargetChoice>& assignment,
                        const maps::OccupancyMap* occupancy = nullptr);
// True when no target is held by two robots.
bool no_target_twice(const std::vector<TargetChoice>& assignment);

}  // namespace garcia::episode
