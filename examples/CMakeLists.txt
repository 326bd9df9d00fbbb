# Example allocator plugins. They need only the plugin ABI headers (garcia_arena::plugin_api),
# not the garcia libraries, so they build two ways:
#  - with the project (this directory is part of its build): <build>/examples/*.so;
#  - on their own against an installed garcia-arena (find_package(garcia_arena)):
#      cmake -S <prefix>/share/garcia-arena/examples -B plugins && cmake --build plugins
#    (add -DCMAKE_PREFIX_PATH=<prefix> for a prefix CMake does not search by itself).
if(CMAKE_SOURCE_DIR STREQUAL CMAKE_CURRENT_SOURCE_DIR)
  cmake_minimum_required(VERSION 3.22)
  project(garcia_arena_examples LANGUAGES C CXX)
  find_package(garcia_arena 0.1 REQUIRED)
  set(GARCIA_EXAMPLES_OUT ${CMAKE_BINARY_DIR})
else()
  set(GARCIA_EXAMPLES_OUT ${CMAKE_BINARY_DIR}/examples)
endif()

# nearest_first_allocator: a centralized allocator plugin (plugin_api.h), e.g.
# `arena allocate --allocator-plugin <dir>/nearest_first_allocator.so` (docs/allocators.md).
add_library(garcia_example_allocator MODULE nearest_first_plugin.cc)
target_link_libraries(garcia_example_allocator PRIVATE garcia_arena::plugin_api)
target_compile_features(garcia_example_allocator PRIVATE cxx_std_17)
set_target_properties(garcia_example_allocator PROPERTIES
  PREFIX ""
  OUTPUT_NAME nearest_first_allocator
  LIBRARY_OUTPUT_DIRECTORY ${GARCIA_EXAMPLES_OUT})

# nearest_bid_allocator: a distributed (round) allocator plugin in C (round_plugin_api.h),
# e.g. `arena run --allocator-plugin <dir>/nearest_bid_allocator.so`.
add_library(garcia_example_round_allocator MODULE nearest_bid_plugin.c)
target_link_libraries(garcia_example_round_allocator PRIVATE garcia_arena::plugin_api)
set_target_properties(garcia_example_round_allocator PROPERTIES
  C_STANDARD 11
  C_STANDARD_REQUIRED ON
  PREFIX ""
  OUTPUT_NAME nearest_bid_allocator
  LIBRARY_OUTPUT_DIRECTORY ${GARCIA_EXAMPLES_OUT})

# The project's warnings in its own build; the usual ones for a plugin author.
if(TARGET garcia_warnings)
  target_link_libraries(garcia_example_allocator PRIVATE garcia_warnings)
else()
  target_compile_options(garcia_example_allocator PRIVATE -Wall -Wextra -Wpedantic)
endif()
target_compile_options(garcia_example_round_allocator PRIVATE -Wall -Wextra -Wpedantic)
