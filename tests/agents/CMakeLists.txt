# Tests of src/agents (planners, decision round, agents and host over loopback).
# Network tests use ports 21000-21999 and loopback addresses 127.0.<block>.x only.
garcia_add_test(agents_planner_tests
  SOURCES planners/thesis_grid_planner_test.cc planners/direct_planner_test.cc compass_test.cc
  LIBS garcia_agents)
garcia_add_test(agents_core_tests
  SOURCES agent_core_test.cc map_drawing_test.cc
  LIBS garcia_agents)
add_subdirectory(allocators)
