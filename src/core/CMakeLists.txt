# garcia_core: time, the lockstep gate, logging, seeded randomness, IPv4 text, where the data
# is. No third-party dependencies.
add_library(garcia_core
  data_dir.cc
  ipv4.cc
  lockstep_gate.cc
  log.cc
  process_stats.cc
)
target_include_directories(garcia_core PUBLIC ${CMAKE_SOURCE_DIR}/src)
target_link_libraries(garcia_core PUBLIC Threads::Threads ${CMAKE_DL_LIBS} PRIVATE garcia_warnings)
# data_dir.cc: the install layout as relative paths (from bin/ and from the Python package to
# the data directory) and the name of the build tree's marker; no absolute path is compiled in.
target_compile_definitions(garcia_core PRIVATE
  GARCIA_VERSION="${PROJECT_VERSION}"
  GARCIA_BIN_TO_DATA="${GARCIA_BIN_TO_DATA}"
  GARCIA_MODULE_TO_DATA="${GARCIA_MODULE_TO_DATA}"
  GARCIA_BUILD_MARKER="${GARCIA_BUILD_MARKER}")
