# garcia_alloc: allocators (centralized and distributed), the registry and plugin loading.
# Depends on core only: no physics, no net.
add_library(garcia_alloc
  allocate_once.cc
  auction.cc
  builtins.cc
  cbba_agent.cc
  cbba_allocator.cc
  cbba_message.cc
  cbba_runner.cc
  cbba_score.cc
  cbba_table.cc
  column_decided.cc
  cost_csv.cc
  cost_matrix.cc
  forbidden.cc
  costs.cc
  coupled_selection.cc
  coupled_selection_thesis.cc
  greedy.cc
  greedy_online.cc
  hungarian.cc
  hungarian_scan.cc
  params.cc
  plugin_channel.cc
  plugin_loader.cc
  plugin_process.cc
  plugin_round.cc
  plugin_solver.cc
  plugin_worker.cc
  registry.cc
  round_runner.cc
  route_optimum.cc
  routes.cc
  ssi_auction.cc
)
target_include_directories(garcia_alloc PUBLIC ${CMAKE_SOURCE_DIR}/src)
target_link_libraries(garcia_alloc PUBLIC garcia_core Eigen3::Eigen nlohmann_json::nlohmann_json PRIVATE ${CMAKE_DL_LIBS} Threads::Threads garcia_warnings)
# garcia-plugin-worker: runs allocator plugins for arena, which execs it (when it sits beside
# arena) in place of itself because it starts much faster (plugin_worker_main.cc).
add_executable(garcia-plugin-worker plugin_worker_main.cc)
target_link_libraries(garcia-plugin-worker PRIVATE garcia_alloc garcia_warnings)
set_target_properties(garcia-plugin-worker PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
# garcia_arena::plugin_api: the plugin ABI (two C headers, no library) that allocator plugins
# build against; exported by `cmake --install` for find_package(garcia_arena) (cmake/).
add_library(garcia_plugin_api INTERFACE)
target_include_directories(garcia_plugin_api INTERFACE
  $<BUILD_INTERFACE:${CMAKE_SOURCE_DIR}/src>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/garcia_arena>)
set_target_properties(garcia_plugin_api PROPERTIES EXPORT_NAME plugin_api)
add_library(garcia_arena::plugin_api ALIAS garcia_plugin_api)
