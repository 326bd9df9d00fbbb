# The garcia_arena package's tests: pytest with the interpreter the module was built for, one
# ctest entry per file (ctest -j runs them side by side). Ports: test_run.py 26100-26109,
# test_python_allocator.py 26110-26119, test_errors.py 26120-26129, test_example.py (examples/python) 26130-26199.
set(GARCIA_PYTHON_TEST_ENV
  "PYTHONPATH=${CMAKE_BINARY_DIR}/python"
  "GARCIA_ARENA=$<TARGET_FILE:arena>"
  "GARCIA_SOURCE_DIR=${CMAKE_SOURCE_DIR}"
  "GARCIA_BINARY_DIR=${CMAKE_BINARY_DIR}"
  "GARCIA_PYTHON_INSTALL_DIR=${GARCIA_PYTHON_INSTALL_DIR}"
  "GARCIA_EXAMPLE_PLUGIN=$<TARGET_FILE:garcia_example_allocator>"
  # No __pycache__ beside the test files: a run leaves the source tree as it was.
  "PYTHONDONTWRITEBYTECODE=1")
# A sanitizer build (scripts/sanitizers.sh) loads the instrumented module into an interpreter
# that is not: the sanitizer's runtime must come first (LD_PRELOAD), and CPython's own
# allocations alive at exit are no leaks of the project.
set(GARCIA_PYTHON_TEST_PRELOAD "" CACHE STRING
    "Library preloaded into the Python tests' interpreter (a sanitizer runtime), or empty")
if(GARCIA_PYTHON_TEST_PRELOAD)
  list(APPEND GARCIA_PYTHON_TEST_ENV "LD_PRELOAD=${GARCIA_PYTHON_TEST_PRELOAD}"
       "ASAN_OPTIONS=detect_leaks=0")
endif()
foreach(name run python_allocator errors allocate install example)
  add_test(NAME python.test_${name}
           COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider
                   ${CMAKE_CURRENT_SOURCE_DIR}/test_${name}.py
           WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  set_tests_properties(python.test_${name} PROPERTIES TIMEOUT 600 LABELS python
                       ENVIRONMENT "${GARCIA_PYTHON_TEST_ENV}")
endforeach()
