// One robot of a team, built by one function wherever it runs: robot i of an episode
// (episode_rig.cc) and the standalone `arena agent` (cli/agent_command.cc), so the two cannot
// drift apart (its onboard map, its planner choice, its random stream).
#pragma once

#include <cstdint>
#include <memory>
#include <string>

#include "agents/agent_config.h"
#include "agents/robot_agent.h"

namespace garcia::episode {

struct RobotRecipe {
  agents::AgentConfig config;  // everything but the onboard map (filled here); planner may be
                               // "auto" (chosen here by the map)
  std::string arena;           // the arena its onboard map is of (a name, file or open-RxC)
  std::string models_dir;      // where the arenas are
  std::uint64_t seed = 0;      // the run's seed
  int index = 0;               // its index in the team: its random stream agent_rng(seed, index)
};

// Fills the onboard map (arena_occupancy) and the planner (choose_planner), then builds the
// agent (its endpoint opens now). Throws what RobotAgent and arena_occupancy throw.
std::unique_ptr<agents::RobotAgent> build_robot(RobotRecipe recipe, net::EndpointConfig endpoint,
                                                net::EndpointServices services,
                                                const alloc::AllocatorRegistry& registry,
                                                RobotHardware& body, const SimClock& clock,
                                                LockstepGate* gate);

}  // namespace garcia::episode
