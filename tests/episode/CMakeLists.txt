# Episode layer tests. Network tests use ports 22000-22199, 22310-22359 (loss, plugins),
# 22400-22549, 27000-27149 and 27400-27499 (missions), 24200-24299 (shipped scenarios) and
# 27500-27509 (tiled physics) on loopback, distinct per TEST case.
garcia_add_test(episode_tests
  SOURCES scenario_json_test.cc scenario_fields_test.cc overrides_test.cc records_json_test.cc
          episode_test.cc
          paths_image_test.cc sweep_test.cc shipped_scenarios_test.cc loss_recovery_test.cc
          plugin_episode_test.cc obstacle_check_test.cc motion_outcome_test.cc
          sweep_aggregate_test.cc
          arena_occupancy_test.cc assignment_cost_test.cc planner_choice_test.cc
          mission_json_test.cc mission_tracker_test.cc mission_result_test.cc
          mission_driver_unit_test.cc mission_marks_test.cc fd_budget_test.cc
          event_effects_test.cc episode_tiles_test.cc
  LIBS garcia_episode
  TIMEOUT 600)
# The radio: the scenario block, and whole episodes (range, walls, the split team; ports
# 36100-36199).
garcia_add_test(radio_episode_tests
  SOURCES radio_spec_test.cc radio_episode_test.cc
  LIBS garcia_episode
  TIMEOUT 600)
# Missions with real physics and sockets (ports 22400-22549, 27100-27149 events, 27400-27499
# on-change).
garcia_add_test(mission_tests
  SOURCES mission_driver_test.cc mission_routes_test.cc mission_on_change_test.cc
          mission_events_test.cc
  LIBS garcia_episode
  TIMEOUT 900)
# Autonomous missions: the team starts its rounds itself (ports 27000-27099).
garcia_add_test(mission_autonomous_tests
  SOURCES mission_autonomous_test.cc
  LIBS garcia_episode
  TIMEOUT 600)
# The sweep tests exec the arena binary; the plugin tests load the example and a bad plugin.
add_dependencies(episode_tests arena garcia_example_allocator garcia_test_bad_out_of_range_plugin
                 garcia_example_round_allocator garcia_test_round_crash_plugin)
target_compile_definitions(episode_tests PRIVATE
  GARCIA_EXAMPLE_PLUGIN="$<TARGET_FILE:garcia_example_allocator>"
  GARCIA_EXAMPLE_ROUND_PLUGIN="$<TARGET_FILE:garcia_example_round_allocator>"
  GARCIA_BAD_OUT_OF_RANGE_PLUGIN="$<TARGET_FILE:garcia_test_bad_out_of_range_plugin>"
  GARCIA_ROUND_CRASH_PLUGIN="$<TARGET_FILE:garcia_test_round_crash_plugin>")
# Slurm sweeps: the sbatch script run by bash, without a cluster (ports 24520-24539), and real
# single-node clusters the tests start and stop (slurm_cluster.sh; slurmctld/slurmd on 24580-24583,
# sweeps on 24540-24579), one cluster at a time.
garcia_add_test(slurm_tests
  SOURCES slurm_script_test.cc slurm_backend_test.cc
  LIBS garcia_episode
  TIMEOUT 600
  LABELS slurm
  RESOURCE_LOCK slurm_cluster)
add_dependencies(slurm_tests arena)

# Motion scenarios: 3 x 20 real episodes as arena child processes, two at a time (ports
# 22700-22899).
garcia_add_test(motion_scenario_tests
  SOURCES motion_scenarios_test.cc
  LIBS garcia_episode
  TIMEOUT 900)
add_dependencies(motion_scenario_tests arena)

# Unknown scenario fields (unknown_fields.cc) and the documentation against the code and the
# schemas. No network.
garcia_add_test(episode_fields_tests
  SOURCES unknown_fields_test.cc docs_consistency_test.cc
  LIBS garcia_episode
  TIMEOUT 120)

# Whole episodes under control auth (docs/security.md), ports 34400-34405.
garcia_add_test(episode_auth_tests
  SOURCES episode_auth_test.cc
  LIBS garcia_episode
  TIMEOUT 300)
