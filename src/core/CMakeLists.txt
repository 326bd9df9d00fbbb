# garcia_core: time, the lockstep gate, logging, seeded randomness, IPv4 text. No third-party dependencies.
add_library(garcia_core
  ipv4.cc
  lockstep_gate.cc
  log.cc
  process_stats.cc
)
target_include_directories(garcia_core PUBLIC ${CMAKE_SOURCE_DIR}/src)
target_link_libraries(garcia_core PUBLIC Threads::Threads PRIVATE garcia_warnings)
