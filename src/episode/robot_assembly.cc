#include "episode/robot_assembly.h"

#include "agents/agent_rng.h"
#include "episode/arena_occupancy.h"
#include "episode/planner_choice.h"

namespace garcia::episode {

std::unique_ptr<agents::RobotAgent> build_robot(RobotRecipe recipe, net::EndpointConfig endpoint,
                                                net::EndpointServices services,
                                                const alloc::AllocatorRegistry& registry,
                                                RobotHardware& body, const SimClock& clock,
                                                LockstepGate* gate) {
  agents::AgentConfig& config = recipe.config;
  // The onboard map of the arena (computed once per process and arena, shared by the team).
  config.occupancy = arena_occupancy(recipe.arena, recipe.models_dir);
  config.planner = choose_planner(config.planner, *config.occupancy, 0);  // the team: unknown
  return std::make_unique<agents::RobotAgent>(config, std::move(endpoint), services, registry,
                                              body, clock, gate,
                                              agents::agent_rng(recipe.seed, recipe.index));
}

}  // namespace garcia::episode
