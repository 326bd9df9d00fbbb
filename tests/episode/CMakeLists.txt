# Episode layer tests. Network tests use ports 22000-22199, 22310-22331 (loss) and 24200-24299
# (shipped scenarios) on loopback, distinct per TEST case.
garcia_add_test(episode_tests
  SOURCES scenario_json_test.cc overrides_test.cc records_json_test.cc episode_test.cc
          paths_image_test.cc sweep_test.cc shipped_scenarios_test.cc loss_recovery_test.cc
  LIBS garcia_episode
  TIMEOUT 600)
# The sweep tests exec the arena binary.
add_dependencies(episode_tests arena)
