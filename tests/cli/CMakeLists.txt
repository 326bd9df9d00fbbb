# Tests of the arena binary's episode commands (they exec it), on loopback; each file's ports
# are in tests/port_blocks.cmake.
garcia_add_test(cli_tests
  SOURCES run_command_test.cc run_options_test.cc report_command_test.cc bench_episode_test.cc
          run_failures_test.cc run_early_end_test.cc
  LIBS garcia_core nlohmann_json::nlohmann_json mujoco::mujoco
  TIMEOUT 600)
add_dependencies(cli_tests arena)

# The real-endpoint options of arena run (--host external, --bind, --broadcast, --allow-hosts):
# refusals, and a loopback run driven by the realnet tests' thesis_host. Ports 23500-23599.
garcia_add_test(cli_endpoint_tests
  SOURCES run_endpoints_test.cc
  LIBS garcia_core nlohmann_json::nlohmann_json mujoco::mujoco
  TIMEOUT 300)
target_compile_definitions(cli_endpoint_tests PRIVATE
                           CLI_THESIS_HOST="$<TARGET_FILE:thesis_host>")
add_dependencies(cli_endpoint_tests arena thesis_host)

# arena allocate, arena list and arena agent through the binary: errors, exit codes, a correct
# run's JSON. The agent cases that bind use 127.0.71.x, ports 24400-24409.
garcia_add_test(cli_command_error_tests
  SOURCES allocate_command_test.cc agent_command_test.cc list_command_test.cc
  LIBS garcia_core nlohmann_json::nlohmann_json mujoco::mujoco
  TIMEOUT 300)
add_dependencies(cli_command_error_tests arena garcia_test_bad_out_of_range_plugin
                 garcia_example_allocator garcia_example_round_allocator)
target_compile_definitions(cli_command_error_tests PRIVATE
  GARCIA_BAD_OUT_OF_RANGE_PLUGIN="$<TARGET_FILE:garcia_test_bad_out_of_range_plugin>"
  GARCIA_EXAMPLE_PLUGIN="$<TARGET_FILE:garcia_example_allocator>"
  GARCIA_EXAMPLE_ROUND_PLUGIN="$<TARGET_FILE:garcia_example_round_allocator>")
# `arena agent --seed --index` against the same robot stepped in-process (it links the agents).
garcia_add_test(cli_agent_reproduces_tests
  SOURCES agent_reproduces_test.cc
  LIBS garcia_agents nlohmann_json::nlohmann_json mujoco::mujoco
  TIMEOUT 120)
add_dependencies(cli_agent_reproduces_tests arena)
# `arena controller` (its menu: src/cli/host_console.*) through a pipe against in-process robot
# agents (ports 21100-21101, addresses 127.0.6.x).
garcia_add_test(cli_console_tests
  SOURCES host_console_test.cc
  LIBS garcia_agents garcia_physics
  TIMEOUT 300)
add_dependencies(cli_console_tests arena)

# What a first use of the binary tripped over: sweep paths and outcome words, scenario errors,
# report contents (through `arena run`, `arena sweep` and `arena report`). Ports 33000-33999.
garcia_add_test(cli_first_use_tests
  SOURCES sweep_paths_test.cc scenario_errors_test.cc report_content_test.cc
  LIBS garcia_core nlohmann_json::nlohmann_json mujoco::mujoco
  TIMEOUT 600)
add_dependencies(cli_first_use_tests arena garcia_example_allocator
                 garcia_test_bad_out_of_range_plugin)
target_compile_definitions(cli_first_use_tests PRIVATE
  GARCIA_EXAMPLE_PLUGIN="$<TARGET_FILE:garcia_example_allocator>"
  GARCIA_BAD_OUT_OF_RANGE_PLUGIN="$<TARGET_FILE:garcia_test_bad_out_of_range_plugin>")

# The rogue robot beside the shipped scenario, without and with control auth (real time).
garcia_add_test(cli_rogue_tests
  SOURCES rogue_test.cc
  LIBS garcia_core nlohmann_json::nlohmann_json mujoco::mujoco
  TIMEOUT 300)
add_dependencies(cli_rogue_tests arena)
