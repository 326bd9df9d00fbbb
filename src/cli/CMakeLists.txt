# garcia_physics_demo: the physics demo and benchmark drivers (a square patrol, the timed N-robot
# run) that `arena demo`, `arena bench physics`, bench/physics_bench and the physics tests share;
# outside the physics library, which holds only what an episode runs.
add_library(garcia_physics_demo demo_drive.cc physics_bench.cc)
target_include_directories(garcia_physics_demo PUBLIC ${CMAKE_SOURCE_DIR}/src)
target_link_libraries(garcia_physics_demo PUBLIC garcia_physics PRIVATE garcia_warnings)

# arena: the command-line front end. One file per subcommand; main.cc has the registration list.
add_executable(arena
  main.cc
  bench_command.cc
  bench_physics.cc
  allocate_command.cc
  bench_alloc.cc
  bench_cbba.cc
  bench_render.cc
  demo_command.cc
)
target_link_libraries(arena PRIVATE garcia_core CLI11::CLI11 garcia_warnings)
target_link_libraries(arena PRIVATE garcia_physics garcia_physics_demo nlohmann_json::nlohmann_json)
target_link_libraries(arena PRIVATE garcia_alloc)
target_link_libraries(arena PRIVATE garcia_render)
# The binary sits at the top of the build tree: build/arena.
set_target_properties(arena PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
# Allocator plugins run in garcia-plugin-worker, found beside arena.
add_dependencies(arena garcia-plugin-worker)
# Real endpoints: `arena agent` (a standalone robot) and its no-physics body.
target_sources(arena PRIVATE agent_command.cc agent_report.cc instant_body.cc)
# The rogue robot of the control-auth demonstration (docs/security.md).
target_sources(arena PRIVATE rogue_command.cc bench_net.cc)
target_link_libraries(arena PRIVATE garcia_agents)
# Episodes: `arena run`, `arena sweep` (local or Slurm, and its collect / resume), `arena render`,
# `arena list`, `arena bench episode`.
target_sources(arena PRIVATE run_command.cc scenario_options.cc sweep_command.cc sweep_report.cc sweep_slurm.cc
                             render_command.cc list_command.cc bench_episode.cc report_command.cc)
target_link_libraries(arena PRIVATE garcia_episode)
# The interactive host: `arena controller` and its menu (host_console).
target_sources(arena PRIVATE controller_command.cc host_console.cc)
# The replay page and MCAP export: `arena view`, `arena export` (and run --view / --mcap).
target_sources(arena PRIVATE view_command.cc)
target_link_libraries(arena PRIVATE garcia_view)
