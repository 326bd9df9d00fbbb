// The exhaustive optimum of a small static mission (docs/missions.md, "The optimum"): at most
// 3 robots and 8 targets, every target known at t = 0 and a replan policy (so the robots
// decide routes). The first round's plan (robot 0's decision record: the matrices it solved
// and every robot's route) is compared with the best plan on the same matrices, for the sum
// of route lengths and for the longest route.
#pragma once

#include <optional>
#include <vector>

#include "agents/agent_result.h"
#include "episode/result.h"

namespace garcia::episode {

// The gaps, or nothing when the mission is not small and static, the first round did not
// decide routes, or its plan leaves a target off every route (a one-target allocator with
// more targets than robots: there is no plan of the whole mission to compare).
std::optional<MissionOptimumOut> mission_optimum(const Scenario& s,
                                                 const std::vector<agents::AgentResult>& agents);

}  // namespace garcia::episode
