# The thesis's own robot program (AppServer, Appendices C-G, transcribed) built as a test peer
# over stand-ins for the Garcia API and PracticalSocket (standins/), and the tests that run it
# beside this project's robots. The listings are 2008 C++ (C++98, a global named 'begin'):
# compiled as such, with warnings off, never with garcia_warnings.

add_library(thesis_standins STATIC standins/PracticalSocket.cpp standins/acpGarcia.cpp
                                   standins/host_lookup.cpp)
target_include_directories(thesis_standins PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/standins)
target_compile_options(thesis_standins PRIVATE -w)

add_executable(thesis_appserver AppServer.cpp common_fns.cpp)
set_target_properties(thesis_appserver PROPERTIES CXX_STANDARD 98 CXX_EXTENSIONS ON
                                                  CXX_STANDARD_REQUIRED ON)
target_include_directories(thesis_appserver PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
# -O0: the main loop spins on the global 'begin' that another thread sets, with no
# synchronization; an optimizer may hoist the load and never see BEGIN. Unoptimized, the
# program runs as its author ran it.
target_compile_options(thesis_appserver PRIVATE -w -O0 -include
                       ${CMAKE_CURRENT_SOURCE_DIR}/standins/thesis_compat.h)
target_link_libraries(thesis_appserver PRIVATE thesis_standins Threads::Threads)

# Mixed teams on loopback: AppServers, `arena run --host external` and the realnet tests'
# thesis_host, paced by the listing's own sleeps (real time): one test at a time.
garcia_add_test(thesis_peer_tests
  SOURCES mixed_team_test.cc
  LIBS garcia_core nlohmann_json::nlohmann_json mujoco::mujoco
  LABELS thesis
  RESOURCE_LOCK thesis_peers
  TIMEOUT 200)
target_compile_definitions(thesis_peer_tests PRIVATE
                           THESIS_APPSERVER="$<TARGET_FILE:thesis_appserver>"
                           THESIS_HOST="$<TARGET_FILE:thesis_host>")
add_dependencies(thesis_peer_tests thesis_appserver thesis_host arena)
