// Which planner an episode's robots use when the scenario leaves it to the arena ("planner"
// omitted or "auto"): a map-aware planner where the arena's occupancy map blocks any cell,
// else the thesis's own grid paths (docs/motion.md, "Occupancy").
#pragma once

#include <string>

#include "maps/occupancy.h"

namespace garcia::episode {

inline constexpr const char* kAutoPlanner = "auto";         // the scenario's default
inline constexpr const char* kMapPlanner = "astar";         // auto, on a map with blocked cells
inline constexpr const char* kOpenPlanner = "thesis-grid";  // auto, on a map with none

// `requested` unless it is "auto" (or empty); then kMapPlanner if `map` blocks a cell, else
// kOpenPlanner.
std::string choose_planner(const std::string& requested, const maps::OccupancyMap& map);

}  // namespace garcia::episode
