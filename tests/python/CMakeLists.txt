# The garcia_arena package's tests: pytest with the interpreter the module was built for, one
# ctest entry per file (ctest -j runs them side by side). Ports: test_run.py 26100-26109,
# test_python_allocator.py 26110-26119, test_errors.py 26120-26129, test_example.py (examples/python) 26130-26199.
set(GARCIA_PYTHON_TEST_ENV
  "PYTHONPATH=${CMAKE_BINARY_DIR}/python"
  "GARCIA_ARENA=$<TARGET_FILE:arena>"
  "GARCIA_SOURCE_DIR=${CMAKE_SOURCE_DIR}"
  "GARCIA_BINARY_DIR=${CMAKE_BINARY_DIR}"
  "GARCIA_PYTHON_INSTALL_DIR=${GARCIA_PYTHON_INSTALL_DIR}"
  "GARCIA_EXAMPLE_PLUGIN=$<TARGET_FILE:garcia_example_allocator>")
foreach(name run python_allocator errors allocate install example)
  add_test(NAME python.test_${name}
           COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider
                   ${CMAKE_CURRENT_SOURCE_DIR}/test_${name}.py
           WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  set_tests_properties(python.test_${name} PROPERTIES TIMEOUT 600 LABELS python
                       ENVIRONMENT "${GARCIA_PYTHON_TEST_ENV}")
endforeach()
