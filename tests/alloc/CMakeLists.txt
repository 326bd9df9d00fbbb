# Tests of src/alloc (no physics, no network).
garcia_add_test(alloc_tests
  SOURCES allocate_once_test.cc auction_test.cc builtins_test.cc cbba_agent_test.cc cbba_test.cc
          column_decided_test.cc cost_csv_test.cc cost_matrix_test.cc forbidden_test.cc
          costs_test.cc coupled_selection_test.cc
          coupled_selection_thesis_test.cc greedy_online_test.cc greedy_test.cc
          hungarian_test.cc hungarian_exact_test.cc hungarian_scan_test.cc round_runner_test.cc
          route_optimum_test.cc routes_test.cc ssi_auction_test.cc
  LIBS garcia_alloc)

# Plugin loading: the example plugin plus two deliberately broken libraries.
add_library(garcia_test_wrong_abi_plugin MODULE wrong_abi_plugin.cc)
add_library(garcia_test_no_entry_plugin MODULE no_entry_plugin.cc)
foreach(lib garcia_test_wrong_abi_plugin garcia_test_no_entry_plugin)
  target_include_directories(${lib} PRIVATE ${CMAKE_SOURCE_DIR}/src)
  target_link_libraries(${lib} PRIVATE garcia_warnings)
endforeach()
# Plugins whose solve() output breaks the contract one way each (bad_output_plugin.cc).
set(bad_output_modes out_of_range below_minus_one unwritten overrun duplicates null_solve
    null_descriptor crash)
set(bad_output_defs "")
set(mode_number 1)
foreach(mode ${bad_output_modes})
  set(lib garcia_test_bad_${mode}_plugin)
  add_library(${lib} MODULE bad_output_plugin.cc)
  target_include_directories(${lib} PRIVATE ${CMAKE_SOURCE_DIR}/src)
  target_link_libraries(${lib} PRIVATE garcia_warnings)
  target_compile_definitions(${lib} PRIVATE BAD_OUTPUT_MODE=${mode_number})
  string(TOUPPER ${mode} upper)
  list(APPEND bad_output_defs "GARCIA_BAD_${upper}_PLUGIN=\"$<TARGET_FILE:${lib}>\"")
  list(APPEND bad_output_libs ${lib})
  math(EXPR mode_number "${mode_number} + 1")
endforeach()
# Round (distributed) plugins, correct or broken one way each (bad_round_plugin.cc).
set(bad_round_modes good wrong_abi null_descriptor null_advance out_of_range wrong_length nan
    crash abort hang bad_bid replaced_pointer own_mismatch overrun refuse_params bad_wire
    crash_in_entry)
set(mode_number 1)
foreach(mode ${bad_round_modes})
  set(lib garcia_test_round_${mode}_plugin)
  add_library(${lib} MODULE bad_round_plugin.cc)
  target_include_directories(${lib} PRIVATE ${CMAKE_SOURCE_DIR}/src)
  target_link_libraries(${lib} PRIVATE garcia_warnings)
  target_compile_definitions(${lib} PRIVATE BAD_ROUND_MODE=${mode_number})
  string(TOUPPER ${mode} upper)
  list(APPEND bad_output_defs "GARCIA_ROUND_${upper}_PLUGIN=\"$<TARGET_FILE:${lib}>\"")
  list(APPEND bad_output_libs ${lib})
  math(EXPR mode_number "${mode_number} + 1")
endforeach()
garcia_add_test(alloc_plugin_tests
  SOURCES plugin_channel_test.cc plugin_loader_test.cc plugin_output_test.cc
          plugin_process_test.cc plugin_round_test.cc
  LIBS garcia_alloc ${CMAKE_DL_LIBS})
add_dependencies(alloc_plugin_tests garcia_example_allocator
                 garcia_example_round_allocator garcia_test_wrong_abi_plugin
                 garcia_test_no_entry_plugin ${bad_output_libs})
target_compile_definitions(alloc_plugin_tests PRIVATE
  GARCIA_EXAMPLE_PLUGIN="$<TARGET_FILE:garcia_example_allocator>"
  GARCIA_EXAMPLE_ROUND_PLUGIN="$<TARGET_FILE:garcia_example_round_allocator>"
  GARCIA_WRONG_ABI_PLUGIN="$<TARGET_FILE:garcia_test_wrong_abi_plugin>"
  GARCIA_NO_ENTRY_PLUGIN="$<TARGET_FILE:garcia_test_no_entry_plugin>"
  ${bad_output_defs})
