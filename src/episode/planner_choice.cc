#include "episode/planner_choice.h"

namespace garcia::episode {

std::string choose_planner(const std::string& requested, const maps::OccupancyMap& map) {
  if (!requested.empty() && requested != kAutoPlanner) return requested;
  return map.blocked_count() > 0 ? kMapPlanner : kOpenPlanner;
}

}  // namespace garcia::episode
