# garcia_arena._core: the Python package's compiled part (pybind11), beside the package's pure
# Python files in <build>/python/garcia_arena, so PYTHONPATH=<build>/python imports it.
pybind11_add_module(garcia_python MODULE
  module.cc
  allocator_bindings.cc
  json_bridge.cc
  python_allocator.cc
  python_registry.cc
  run_binding.cc
  scenario_binding.cc
  trajectory_array.cc
)
target_include_directories(garcia_python PRIVATE ${CMAKE_SOURCE_DIR}/src)
target_link_libraries(garcia_python PRIVATE garcia_episode garcia_alloc garcia_core
                      nlohmann_json::nlohmann_json garcia_warnings)
set(GARCIA_PYTHON_PACKAGE_DIR ${CMAKE_BINARY_DIR}/python/garcia_arena)
set_target_properties(garcia_python PROPERTIES
  OUTPUT_NAME _core
  LIBRARY_OUTPUT_DIRECTORY ${GARCIA_PYTHON_PACKAGE_DIR})
# The pure-Python files, copied next to the module at every build.
file(GLOB GARCIA_PYTHON_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/python/garcia_arena/*.py)
foreach(f ${GARCIA_PYTHON_SOURCES})
  get_filename_component(n ${f} NAME)
  add_custom_command(TARGET garcia_python POST_BUILD
    COMMAND ${CMAKE_COMMAND} -E copy_if_different ${f} ${GARCIA_PYTHON_PACKAGE_DIR}/${n})
endforeach()
# Allocator plugins run in garcia-plugin-worker, which a plugin host looks for beside the
# library holding its code when its program (python3) has none beside it.
add_dependencies(garcia_python garcia-plugin-worker)
add_custom_command(TARGET garcia_python POST_BUILD
  COMMAND ${CMAKE_COMMAND} -E copy_if_different $<TARGET_FILE:garcia-plugin-worker>
          ${GARCIA_PYTHON_PACKAGE_DIR}/garcia-plugin-worker)

# cmake --install: the package into <prefix>/${GARCIA_PYTHON_INSTALL_DIR}/garcia_arena.
install(TARGETS garcia_python LIBRARY DESTINATION ${GARCIA_PYTHON_INSTALL_DIR}/garcia_arena)
install(FILES ${GARCIA_PYTHON_SOURCES} DESTINATION ${GARCIA_PYTHON_INSTALL_DIR}/garcia_arena)
install(PROGRAMS $<TARGET_FILE:garcia-plugin-worker>
        DESTINATION ${GARCIA_PYTHON_INSTALL_DIR}/garcia_arena)
