// Assignment quality for result.json: the summed start-to-target distance (cell centres,
// metres) of the assignment as run, of the optimal assignment on the same matrix, and the gap;
// and the validity / agreement checks.
#pragma once

#include <optional>
#include <vector>

#include "episode/result.h"
#include "episode/scenario.h"
#include "physics/grid.h"

namespace garcia::episode {

using TargetChoice = std::optional<int>;  // a robot's target index, or none

// Robots x targets distances in metres: cell distance x square (what every robot ranks by).
std::vector<std::vector<double>> distance_matrix_m(const Scenario& s, const GridSpec& grid);
// Chosen vs optimal (linear sum assignment) on distance_matrix_m.
CostOut assignment_cost(const Scenario& s, const GridSpec& grid,
                        const std::vector<TargetChoice>& assignment);
// True when no target is held by two robots.
bool no_target_twice(const std::vector<TargetChoice>& assignment);

}  // namespace garcia::episode
