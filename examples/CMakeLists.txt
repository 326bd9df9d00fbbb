# Examples. nearest_first_allocator: an allocator plugin loaded at run time with
# `arena allocate --allocator-plugin <build>/examples/nearest_first_allocator.so` (see
# docs/allocators.md). It needs only the plugin_api.h header, not the garcia libraries.
add_library(garcia_example_allocator MODULE nearest_first_plugin.cc)
target_include_directories(garcia_example_allocator PRIVATE ${CMAKE_SOURCE_DIR}/src)
target_link_libraries(garcia_example_allocator PRIVATE garcia_warnings)
set_target_properties(garcia_example_allocator PROPERTIES
  PREFIX ""
  OUTPUT_NAME nearest_first_allocator
  LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/examples)

# nearest_bid_allocator: a distributed (round) allocator plugin in C (round_plugin_api.h),
# e.g. `arena run --allocator-plugin <build>/examples/nearest_bid_allocator.so`.
add_library(garcia_example_round_allocator MODULE nearest_bid_plugin.c)
target_include_directories(garcia_example_round_allocator PRIVATE ${CMAKE_SOURCE_DIR}/src)
target_compile_options(garcia_example_round_allocator PRIVATE -Wall -Wextra -Wpedantic)
set_target_properties(garcia_example_round_allocator PROPERTIES
  C_STANDARD 11
  C_STANDARD_REQUIRED ON
  PREFIX ""
  OUTPUT_NAME nearest_bid_allocator
  LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/examples)
