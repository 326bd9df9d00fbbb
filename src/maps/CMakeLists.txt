# garcia_maps: the map types every layer above core shares: the arena's grid (GridSpec), compass
# facings and their yaws, and the occupancy map a robot carries. Depends on core only.
add_library(garcia_maps compass.cc)
target_include_directories(garcia_maps PUBLIC ${CMAKE_SOURCE_DIR}/src)
target_link_libraries(garcia_maps PUBLIC garcia_core PRIVATE garcia_warnings)
