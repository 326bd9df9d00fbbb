// Which planner an episode's robots use when the scenario leaves it to the arena ("planner"
// omitted or "auto"): for a team of kCrowdRobots or more, cooperative A* in space and time
// (robots that would cross each other's paths wait instead); else a map-aware planner where the
// arena's occupancy map blocks any cell, else the thesis's own grid paths (docs/motion.md,
// "Occupancy").
#pragma once

#include <string>

#include "maps/occupancy.h"

namespace garcia::episode {

inline constexpr const char* kAutoPlanner = "auto";         // the scenario's default
inline constexpr const char* kMapPlanner = "astar";         // auto, on a map with blocked cells
inline constexpr const char* kOpenPlanner = "thesis-grid";  // auto, on a map with none
inline constexpr const char* kCrowdPlanner = "prioritized";  // auto, for a big team
// From this many robots "auto" means kCrowdPlanner: the thesis's grid paths cross (at 100
// robots on open-40x40 they left 36 robots off their targets after 77 collisions).
inline constexpr int kCrowdRobots = 10;

// `requested` unless it is "auto" (or empty); then kCrowdPlanner for `robots` >= kCrowdRobots,
// kMapPlanner if `map` blocks a cell, else kOpenPlanner. `robots` 0: the team is not known (a
// standalone robot), so only the map decides.
std::string choose_planner(const std::string& requested, const maps::OccupancyMap& map,
                           int robots);

// Why "auto" chose `chosen` ("a team of 100 robots", "the map blocks cells", "an open map"),
// for the run's log line; "" when the planner was named.
std::string planner_choice_reason(const std::string& requested, const maps::OccupancyMap& map,
                                  int robots);

}  // namespace garcia::episode
