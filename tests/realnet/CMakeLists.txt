# Real endpoints across real interfaces: network-namespace tests (root, as CI runs them) with a
# host program and a stray-traffic program written for the tests. Both speak docs/protocol.md over
# raw POSIX sockets, independently of the project's net library.

# Raw sockets and seeded stray traffic shared by the two test programs.
add_library(realnet_wire STATIC raw_wire.cc fuzz_messages.cc)
target_include_directories(realnet_wire PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(realnet_wire PUBLIC garcia_core PRIVATE garcia_warnings)

# thesis_host: MAP/LOC/TAR/BEGIN, watches beacons, QUIT; JSON report (like AppController).
add_executable(thesis_host thesis_host.cc)
target_link_libraries(thesis_host PRIVATE realnet_wire CLI11::CLI11 nlohmann_json::nlohmann_json
                      garcia_warnings)

# stray_host: QUIT from outside --allow-hosts, fuzzing, WHERE probes.
add_executable(stray_host stray_host.cc)
target_link_libraries(stray_host PRIVATE realnet_wire CLI11::CLI11 nlohmann_json::nlohmann_json
                      garcia_warnings)

# Every namespace test starts several MuJoCo processes and paces them in real time: they run one
# at a time (RESOURCE_LOCK realnet_lab), not side by side under ctest -j.
set(REALNET_DEFS REALNET_THESIS_HOST="$<TARGET_FILE:thesis_host>"
                 REALNET_STRAY_HOST="$<TARGET_FILE:stray_host>"
                 REALNET_ARENA="$<TARGET_FILE:arena>"
                 REALNET_LOG_ROOT="${CMAKE_CURRENT_BINARY_DIR}/logs")

# The namespace lab (bridge, veths, processes, cleanup) and its own checks.
garcia_add_test(realnet_netns_lab_tests
  SOURCES netns_lab_test.cc netns_lab.cc
  LIBS realnet_wire
  LABELS realnet
  RESOURCE_LOCK realnet_lab
  TIMEOUT 120)
target_compile_definitions(realnet_netns_lab_tests PRIVATE ${REALNET_DEFS})

# Unit tests of the real-endpoint pieces of the net layer (sources under tests/net mirror
# src/net; registered here so that the net layer's test list stays its owner's).
garcia_add_test(net_realnet_address_tests
  SOURCES ../net/allow_list_test.cc ../net/address_range_test.cc ../net/endpoint_allow_test.cc
  LIBS garcia_net)
target_include_directories(net_realnet_address_tests PRIVATE ${CMAKE_SOURCE_DIR}/tests/net)

# The issue's exchanges across namespaces: standalone robots (arena agent), the test host,
# the thesis's default ports, a stray host outside --allow-hosts, 1,000 + 1,000 stray messages.
garcia_add_test(realnet_endpoint_tests
  SOURCES real_endpoints_test.cc team_exchange.cc netns_lab.cc
  LIBS realnet_wire nlohmann_json::nlohmann_json
  LABELS realnet
  RESOURCE_LOCK realnet_lab
  TIMEOUT 400)
target_compile_definitions(realnet_endpoint_tests PRIVATE ${REALNET_DEFS})
add_dependencies(realnet_endpoint_tests thesis_host stray_host arena)

# arena run --host external across namespaces: the test host drives 3 simulated robots of one
# arena run (--bind, --broadcast, --allow-hosts) and a standalone arena agent.
garcia_add_test(realnet_external_host_tests
  SOURCES external_host_test.cc team_exchange.cc netns_lab.cc
  LIBS realnet_wire nlohmann_json::nlohmann_json
  LABELS realnet
  RESOURCE_LOCK realnet_lab
  TIMEOUT 400)
target_compile_definitions(realnet_external_host_tests PRIVATE ${REALNET_DEFS})
add_dependencies(realnet_external_host_tests thesis_host arena)

# An on-idle mission under thesis_host --rounds 2 on loopback (no namespaces, no root): every
# target served by ground truth in two rounds, and one round only leaving two open. Ports
# 27210-27213.
garcia_add_test(realnet_mission_host_tests
  SOURCES mission_host_test.cc
  LIBS garcia_core nlohmann_json::nlohmann_json mujoco::mujoco
  TIMEOUT 400)
target_compile_definitions(realnet_mission_host_tests PRIVATE ${REALNET_DEFS})
add_dependencies(realnet_mission_host_tests thesis_host arena)
