# Tests of the arena binary's episode commands (they exec it). Ports 22200-22399 on loopback.
garcia_add_test(cli_tests
  SOURCES run_command_test.cc
  LIBS garcia_core nlohmann_json::nlohmann_json mujoco::mujoco
  TIMEOUT 600)
add_dependencies(cli_tests arena)
