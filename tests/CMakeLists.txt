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
