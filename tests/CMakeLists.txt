# GoogleTest suite under ctest. One test program per layer directory; tests mirror sources
# (tests/net/codec_test.cc tests src/net/codec.*).

# garcia_add_test(<name> SOURCES <files...> LIBS <targets...> [LABELS <labels...>] [TIMEOUT s]
#                 [RESOURCE_LOCK <locks...>])
# builds <name> and registers each TEST() with ctest through gtest_discover_tests. Tests that
# share a RESOURCE_LOCK never run at the same time under ctest -j.
function(garcia_add_test name)
  cmake_parse_arguments(T "" "TIMEOUT" "SOURCES;LIBS;LABELS;RESOURCE_LOCK" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE ${T_LIBS} GTest::gtest GTest::gtest_main garcia_warnings)
  target_compile_definitions(${name} PRIVATE GARCIA_MODELS_DIR="${GARCIA_MODELS_DIR}"
                                             GARCIA_BINARY_DIR="${CMAKE_BINARY_DIR}")
  if(NOT T_TIMEOUT)
    set(T_TIMEOUT 300)
  endif()
  # Every test carries its layer's label (layer.net, layer.episode, ...): scripts/sanitizers.sh
  # picks the threaded layers by it.
  get_filename_component(layer ${CMAKE_CURRENT_SOURCE_DIR} NAME)
  list(APPEND T_LABELS layer.${layer})
  # An empty LABELS value would vanish from the list and make the next keyword a label.
  set(props TIMEOUT ${T_TIMEOUT})
  if(T_LABELS)
    list(APPEND props LABELS "${T_LABELS}")
  endif()
  if(T_RESOURCE_LOCK)
    list(APPEND props RESOURCE_LOCK "${T_RESOURCE_LOCK}")
  endif()
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES ${props})
endfunction()

# The port table (port_blocks.cmake): each test file's loopback ports. An overlap fails here, at
# configure time; the `port_blocks` test checks that the test files use only their own blocks.
set_property(GLOBAL PROPERTY GARCIA_PORT_BLOCKS "")
function(garcia_port_block owner first last)
  set_property(GLOBAL APPEND PROPERTY GARCIA_PORT_BLOCKS "${owner}|${first}|${last}")
endfunction()
function(garcia_not_a_port file number why)  # read by check_port_blocks.py only
endfunction()
function(garcia_check_port_blocks)
  get_property(blocks GLOBAL PROPERTY GARCIA_PORT_BLOCKS)
  set(seen "")
  foreach(b IN LISTS blocks)
    string(REPLACE "|" ";" f "${b}")
    list(GET f 0 owner)
    list(GET f 1 first)
    list(GET f 2 last)
    if(first GREATER last)
      message(FATAL_ERROR "tests/port_blocks.cmake: ${owner}: ${first}-${last} is empty")
    endif()
    foreach(o IN LISTS seen)
      string(REPLACE "|" ";" g "${o}")
      list(GET g 0 other)
      list(GET g 1 ofirst)
      list(GET g 2 olast)
      if(NOT (last LESS ofirst OR first GREATER olast))
        message(FATAL_ERROR "tests/port_blocks.cmake: ports ${first}-${last} of ${owner} overlap "
                            "${ofirst}-${olast} of ${other}; give one of them a free block")
      endif()
    endforeach()
    list(APPEND seen "${b}")
  endforeach()
endfunction()
include(${CMAKE_CURRENT_SOURCE_DIR}/port_blocks.cmake)
garcia_check_port_blocks()
add_test(NAME port_blocks
         COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_port_blocks.py
                 ${CMAKE_CURRENT_SOURCE_DIR}/port_blocks.cmake ${CMAKE_CURRENT_SOURCE_DIR})
# The checker itself must fail on a table with an overlap and on a file outside its block.
file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/port_blocks_overlap.cmake
     "garcia_port_block(net/endpoint_test.cc 20000 20499)\n"
     "garcia_port_block(net/fault_test.cc 20400 20699)\n")
add_test(NAME port_blocks.an_overlap_fails
         COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_port_blocks.py
                 ${CMAKE_CURRENT_BINARY_DIR}/port_blocks_overlap.cmake
                 ${CMAKE_CURRENT_SOURCE_DIR} --table-only)
file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/port_blocks_outside.cmake
     "garcia_port_block(net/endpoint_test.cc 20000 20099)\n")
add_test(NAME port_blocks.a_port_outside_its_block_fails
         COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_port_blocks.py
                 ${CMAKE_CURRENT_BINARY_DIR}/port_blocks_outside.cmake
                 ${CMAKE_CURRENT_SOURCE_DIR} --only net/endpoint_test.cc)
set_tests_properties(port_blocks.an_overlap_fails port_blocks.a_port_outside_its_block_fails
                     PROPERTIES WILL_FAIL TRUE)

add_subdirectory(core)
foreach(layer maps physics net alloc plan agents render episode mcap view cli)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${layer}/CMakeLists.txt)
    add_subdirectory(${layer})
  endif()
endforeach()
# The committed fuzz corpus, replayed with the normal build (tests/fuzz).
add_subdirectory(fuzz)
# Real endpoints across network namespaces (root).
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/realnet/CMakeLists.txt)
  add_subdirectory(realnet)
endif()
# The garcia_arena Python package (pytest).
if(GARCIA_BUILD_PYTHON)
  add_subdirectory(python)
  # cmake --install and the Debian package, run from where they are installed (they include
  # the Python package).
  add_subdirectory(install)
endif()
# The thesis's own robot program, transcribed, as a peer of this project's robots (loopback).
add_subdirectory(thesis)
