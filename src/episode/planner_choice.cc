#include "episode/planner_choice.h"

namespace garcia::episode {

namespace {

bool is_auto(const std::string& requested) {
  return requested.empty() || requested == kAutoPlanner;
}

}  // namespace

std::string choose_planner(const std::string& requested, const maps::OccupancyMap& map,
                           int robots) {
  if (!is_auto(requested)) return requested;
  if (robots >= kCrowdRobots) return kCrowdPlanner;
  return map.blocked_count() > 0 ? kMapPlanner : kOpenPlanner;
}

std::string planner_choice_reason(const std::string& requested, const maps::OccupancyMap& map,
                                  int robots) {
  if (!is_auto(requested)) return "";
  if (robots >= kCrowdRobots) {
    return "a team of " + std::to_string(robots) + " robots (" + std::to_string(kCrowdRobots) +
           " or more: paths reserved in space and time)";
  }
  return map.blocked_count() > 0 ? "the arena's map blocks cells" : "an open map";
}

}  // namespace garcia::episode
