# Tests of src/agents (decision round, agents and host over loopback).
# Network tests use ports 21000-21999 and loopback addresses 127.0.<block>.x only.
garcia_add_test(agents_core_tests
  SOURCES agent_core_test.cc agent_autonomous_test.cc map_drawing_test.cc host_core_test.cc
          pref_costs_test.cc vfc_relay_test.cc strategy_cbba_test.cc
  LIBS garcia_agents)
# Teams whose TAR / PREF / XPREF travel in parts (10 x 45 up to 200 x 200), without sockets.
garcia_add_test(agents_scale_tests
  SOURCES agent_scale_test.cc
  LIBS garcia_agents
  TIMEOUT 600)
garcia_add_test(agents_loopback_tests
  SOURCES robot_agent_test.cc participant_loop_test.cc agents_loopback_support.cc
  LIBS garcia_agents garcia_physics
  TIMEOUT 600)
# Motion and sensor reactions on real physics, in lockstep on the test thread (no sockets).
garcia_add_test(agents_motion_tests
  SOURCES agent_motion_test.cc
  LIBS garcia_agents garcia_physics
  TIMEOUT 600)
# Each robot's assignment against its allocator re-run on the matrix it recorded; a strategy
# defined only in its test runs a team.
garcia_add_test(agents_team_assignment_tests
  SOURCES team_assignment_test.cc strategy_registry_test.cc agents_loopback_support.cc
  LIBS garcia_agents garcia_physics
  TIMEOUT 300)
