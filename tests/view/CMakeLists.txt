# The replay page and the MCAP export through the arena binary, checked by independent
# readers run under node: Debian's chromium driven by puppeteer-core, and MCAP's reference
# reader @mcap/core. Their npm packages are installed by `npm ci` from the committed
# package.json and package-lock.json into this build directory (never the source tree).
# Ports 32000-32099 on loopback.
find_program(GARCIA_NPM npm)
find_program(GARCIA_NODE node)
find_program(GARCIA_CHROMIUM chromium)
if(NOT GARCIA_NPM OR NOT GARCIA_NODE OR NOT GARCIA_CHROMIUM)
  message(WARNING "view_tests need node, npm and chromium (scripts/deps.sh installs them)")
  return()
endif()
set(view_node_dir ${CMAKE_CURRENT_BINARY_DIR}/node)
configure_file(package.json ${view_node_dir}/package.json COPYONLY)
configure_file(package-lock.json ${view_node_dir}/package-lock.json COPYONLY)
add_custom_command(
  OUTPUT ${view_node_dir}/node_modules/.package-lock.json
  COMMAND ${GARCIA_NPM} ci --no-audit --no-fund --prefix ${view_node_dir}
  DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/package-lock.json
  COMMENT "npm ci: puppeteer-core, @mcap/core and fzstd for the view tests")
add_custom_target(view_node_modules DEPENDS ${view_node_dir}/node_modules/.package-lock.json)

garcia_add_test(view_tests
  SOURCES replay_page_test.cc mcap_export_test.cc
  LIBS garcia_core nlohmann_json::nlohmann_json mujoco::mujoco
  TIMEOUT 300
  # ctest runs each case in its own process, and each runs its episode on the same ports.
  RESOURCE_LOCK garcia_view_ports_32000)
add_dependencies(view_tests arena view_node_modules)
target_compile_definitions(view_tests PRIVATE
  GARCIA_VIEW_NODE_PATH="${view_node_dir}/node_modules"
  GARCIA_NODE="${GARCIA_NODE}"
  GARCIA_CHROMIUM="${GARCIA_CHROMIUM}"
  GARCIA_VIEW_TEST_DIR="${CMAKE_CURRENT_SOURCE_DIR}"
  GARCIA_VIEW_OUT_DIR="${CMAKE_CURRENT_BINARY_DIR}")
