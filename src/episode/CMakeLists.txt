# garcia_episode: scenarios, one episode (world + agents + host), result files, sweeps.
add_library(garcia_episode
  arena_occupancy.cc
  assignment_cost.cc
  catalog.cc
  default_scenario.cc
  episode.cc
  episode_collect.cc
  episode_rig.cc
  fd_budget.cc
  event_effects.cc
  json_fields.cc
  mission_autonomous.cc
  mission_driver.cc
  mission_json.cc
  mission_marks.cc
  mission_optimum.cc
  mission_result.cc
  mission_tracker.cc
  motion_outcome.cc
  network_check.cc
  obstacle_check.cc
  overrides.cc
  paths_image.cc
  planner_choice.cc
  progress_line.cc
  radio_json.cc
  radio_nodes.cc
  radio_result.cc
  records_json.cc
  result_json.cc
  scenario_json.cc
  scene_spec.cc
  slurm_backend.cc
  slurm_client.cc
  slurm_options.cc
  slurm_script.cc
  slurm_sweep_file.cc
  sweep_runner.cc
  sweep_spec.cc
  sweep_summary.cc
  sweep_aggregate.cc
  trajectory_csv.cc
)
target_include_directories(garcia_episode PUBLIC ${CMAKE_SOURCE_DIR}/src)
target_link_libraries(garcia_episode
  PUBLIC garcia_agents garcia_alloc garcia_net garcia_physics garcia_render garcia_core
         nlohmann_json::nlohmann_json
  PRIVATE garcia_warnings)
target_compile_definitions(garcia_episode PRIVATE GARCIA_MODELS_DIR="${GARCIA_MODELS_DIR}")
