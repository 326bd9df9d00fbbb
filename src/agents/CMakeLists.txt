# garcia_agents: the robots' minds (RobotAgent = the thesis AppServer), the host
# (HostController = AppController) and the participant runtime. Allocators live in src/alloc,
# motion planners in src/plan.
add_library(garcia_agents
  agent_autonomous.cc
  agent_core.cc
  agent_motion.cc
  agent_relay.cc
  agent_round.cc
  decision_strategy.cc
  strategy_cbba.cc
  vfc_relay.cc
  strategy_centralized.cc
  strategy_registry.cc
  strategy_rounds.cc
  strategy_routes.cc
  strategy_thesis_pref.cc
  host_controller.cc
  host_core.cc
  map_drawing.cc
  motion_controller.cc
  motion_parking.cc
  robot_agent.cc
  participant_loop.cc
  pref_costs.cc
  tick_batch.cc
)
target_include_directories(garcia_agents PUBLIC ${CMAKE_SOURCE_DIR}/src)
# garcia_hardware, not garcia_physics: agents reach their body only through RobotHardware and
# must link without MuJoCo (agents_core_tests links nothing else, so a MuJoCo call here fails).
target_link_libraries(garcia_agents PUBLIC garcia_alloc garcia_plan garcia_net garcia_hardware garcia_core
                      PRIVATE garcia_warnings)
