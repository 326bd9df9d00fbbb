# garcia_plan: motion planners (a robot's path from its cell to its target on the map grid),
# their registry, and parking off a passage. Depends on core and the map types only: no
# physics, no net, no agents.
add_library(garcia_plan
  planner.cc
  thesis_grid_planner.cc
  direct_planner.cc
  grid_search.cc
  astar_planner.cc
  space_time.cc
  reservation_table.cc
  space_time_search.cc
  prioritized_planner.cc
  parking.cc
)
target_include_directories(garcia_plan PUBLIC ${CMAKE_SOURCE_DIR}/src)
target_link_libraries(garcia_plan PUBLIC garcia_maps garcia_hardware garcia_core PRIVATE garcia_warnings)
