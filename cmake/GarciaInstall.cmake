# cmake --install: everything a user runs or builds against, in Debian's layout under the prefix.
#   bin/arena, bin/garcia-plugin-worker           the programs
#   share/garcia-arena/models, scenarios, schemas, examples, scripts   their data (found at run
#                                                 time from bin/: src/core/data_dir.h)
#   include/garcia_arena/alloc/*.h                the plugin ABI (C headers)
#   share/cmake/garcia_arena/                     find_package(garcia_arena): garcia_arena::plugin_api
#   share/pkgconfig/garcia_arena.pc               the same for pkg-config
#   share/man/man1/arena.1.gz                     the manual page (every command's --help)
#   lib/python3.X/dist-packages/garcia_arena      the Python package (src/python/CMakeLists.txt)
include(CMakePackageConfigHelpers)

install(TARGETS arena garcia-plugin-worker RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

# The data: the robot model and arenas, shipped scenarios, JSON schemas, the report script.
install(DIRECTORY models/ DESTINATION ${GARCIA_DATA_INSTALL_DIR}/models)
install(DIRECTORY scenarios/ DESTINATION ${GARCIA_DATA_INSTALL_DIR}/scenarios)
install(DIRECTORY schemas/ DESTINATION ${GARCIA_DATA_INSTALL_DIR}/schemas)
install(PROGRAMS scripts/arena_report.py DESTINATION ${GARCIA_DATA_INSTALL_DIR}/scripts)
# The examples, buildable on their own against the installed package (examples/CMakeLists.txt).
install(FILES examples/CMakeLists.txt examples/nearest_first_plugin.cc examples/nearest_bid_plugin.c
        DESTINATION ${GARCIA_DATA_INSTALL_DIR}/examples)
install(DIRECTORY examples/python/ DESTINATION ${GARCIA_DATA_INSTALL_DIR}/examples/python
        FILES_MATCHING PATTERN "*.py")

# The plugin ABI: the headers keep their source-tree path (alloc/...) under include/garcia_arena,
# so a plugin's #include "alloc/plugin_api.h" reads the same in and out of this tree.
install(FILES src/alloc/plugin_api.h src/alloc/round_plugin_api.h
        DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/garcia_arena/alloc)
set(GARCIA_CMAKE_INSTALL_DIR ${CMAKE_INSTALL_DATADIR}/cmake/garcia_arena)  # arch-independent
install(TARGETS garcia_plugin_api EXPORT garcia_arenaTargets)
install(EXPORT garcia_arenaTargets NAMESPACE garcia_arena:: DESTINATION ${GARCIA_CMAKE_INSTALL_DIR})
configure_package_config_file(cmake/garcia_arenaConfig.cmake.in
  ${CMAKE_BINARY_DIR}/cmake/garcia_arenaConfig.cmake INSTALL_DESTINATION ${GARCIA_CMAKE_INSTALL_DIR}
  PATH_VARS GARCIA_DATA_INSTALL_DIR CMAKE_INSTALL_BINDIR)
write_basic_package_version_file(${CMAKE_BINARY_DIR}/cmake/garcia_arenaConfigVersion.cmake
  COMPATIBILITY SameMinorVersion ARCH_INDEPENDENT)
install(FILES ${CMAKE_BINARY_DIR}/cmake/garcia_arenaConfig.cmake
              ${CMAKE_BINARY_DIR}/cmake/garcia_arenaConfigVersion.cmake
        DESTINATION ${GARCIA_CMAKE_INSTALL_DIR})
configure_file(cmake/garcia_arena.pc.in ${CMAKE_BINARY_DIR}/cmake/garcia_arena.pc @ONLY)
install(FILES ${CMAKE_BINARY_DIR}/cmake/garcia_arena.pc DESTINATION ${CMAKE_INSTALL_DATADIR}/pkgconfig)

# The manual page, written from the built arena's --help texts (cmake/man_page.cmake).
set(GARCIA_MAN_PAGE ${CMAKE_BINARY_DIR}/man/arena.1.gz)
add_custom_command(OUTPUT ${GARCIA_MAN_PAGE}
  COMMAND ${CMAKE_COMMAND} -DARENA=$<TARGET_FILE:arena> -DOUT=${GARCIA_MAN_PAGE}
          -DVERSION=${PROJECT_VERSION} -DDATA_DIR=${GARCIA_DATA_INSTALL_DIR}
          -P ${CMAKE_SOURCE_DIR}/cmake/man_page.cmake
  DEPENDS arena ${CMAKE_SOURCE_DIR}/cmake/man_page.cmake
  COMMENT "Writing the arena(1) manual page")
add_custom_target(garcia_man_page ALL DEPENDS ${GARCIA_MAN_PAGE})
install(FILES ${GARCIA_MAN_PAGE} DESTINATION ${CMAKE_INSTALL_MANDIR}/man1)
install(FILES README.md DESTINATION ${CMAKE_INSTALL_DATADIR}/doc/garcia-arena)  # the package name
