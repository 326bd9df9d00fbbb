cmake_minimum_required(VERSION 3.22)
project(garcia_arena VERSION 0.1.0 LANGUAGES C CXX)

# C++20 everywhere, no compiler extensions, warnings on and treated as the build's business.
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()

option(GARCIA_WERROR "Treat compiler warnings as errors" OFF)
option(GARCIA_BUILD_TESTS "Build the GoogleTest suite" ON)
option(GARCIA_BUILD_BENCH "Build the Google Benchmark programs" ON)
option(GARCIA_BUILD_PYTHON "Build the garcia_arena Python package (pybind11)" ON)

# Warning set shared by every target of the project (added per target, not globally,
# so that system headers and third-party code are not affected).
add_library(garcia_warnings INTERFACE)
target_compile_options(garcia_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow
                                                 -Wnon-virtual-dtor -Wold-style-cast)
if(GARCIA_WERROR)
  target_compile_options(garcia_warnings INTERFACE -Werror)
endif()

# Third-party dependencies: every one is a Debian 12 package (see README, Dependencies).
find_package(Threads REQUIRED)
find_package(mujoco REQUIRED)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(tinyxml2 REQUIRED)
find_package(PNG REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
# MCAP chunk compression (src/mcap): Debian's libzstd-dev.
pkg_check_modules(ZSTD REQUIRED IMPORTED_TARGET libzstd)

# The source tree's models: for the test programs only (tests/CMakeLists.txt). The installed
# binaries find their data at run time (src/core/data_dir.h), never through a path compiled in.
set(GARCIA_MODELS_DIR "${CMAKE_SOURCE_DIR}/models")

# The garcia_arena Python package: Debian's interpreter (python3-dev, python3-numpy), not
# whichever python3 comes first on PATH, unless -DPython3_EXECUTABLE names another.
if(GARCIA_BUILD_PYTHON)
  if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
    set(Python3_EXECUTABLE /usr/bin/python3)
  endif()
  find_package(Python3 REQUIRED COMPONENTS Interpreter Development.Module)
  set(PYBIND11_FINDPYTHON ON)
  find_package(pybind11 2.10 REQUIRED CONFIG)
endif()

# The install layout (Debian's under any prefix) and how the binaries find their data from it.
include(GNUInstallDirs)
set(GARCIA_DATA_INSTALL_DIR "${CMAKE_INSTALL_DATADIR}/garcia-arena")
# Where `cmake --install` puts the Python package, relative to the prefix: a directory Debian's
# python3 searches under /usr and /usr/local (another interpreter: e.g. lib/python3.11/site-packages).
set(GARCIA_PYTHON_INSTALL_DIR "lib/python3/dist-packages")
if(GARCIA_BUILD_PYTHON)
  set(GARCIA_PYTHON_INSTALL_DIR
      "lib/python${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR}/dist-packages")
endif()
set(GARCIA_PYTHON_INSTALL_DIR "${GARCIA_PYTHON_INSTALL_DIR}"
    CACHE STRING "Install directory of the garcia_arena package, relative to the prefix")
file(RELATIVE_PATH GARCIA_BIN_TO_DATA "/p/${CMAKE_INSTALL_BINDIR}" "/p/${GARCIA_DATA_INSTALL_DIR}")
file(RELATIVE_PATH GARCIA_MODULE_TO_DATA "/p/${GARCIA_PYTHON_INSTALL_DIR}/garcia_arena"
     "/p/${GARCIA_DATA_INSTALL_DIR}")
# A program inside this build tree reads the source tree's data: the marker says which.
set(GARCIA_BUILD_MARKER "garcia-arena-build-tree.txt")
file(WRITE "${CMAKE_BINARY_DIR}/${GARCIA_BUILD_MARKER}"
     "# garcia-arena build tree: programs inside it read their data from the source tree.\n"
     "build=${CMAKE_BINARY_DIR}\nsource=${CMAKE_SOURCE_DIR}\n")

# Libraries, one per layer; dependencies point down (cli -> episode -> agents -> alloc/plan/net/physics
# -> maps -> core).
add_subdirectory(src/core)
add_subdirectory(src/maps)
add_subdirectory(src/physics)
add_subdirectory(src/net)
add_subdirectory(src/alloc)
add_subdirectory(src/plan)
add_subdirectory(src/agents)
add_subdirectory(src/render)
add_subdirectory(src/episode)
add_subdirectory(src/mcap)
add_subdirectory(src/view)
add_subdirectory(src/cli)

# The garcia_arena Python package (pybind11).
if(GARCIA_BUILD_PYTHON)
  add_subdirectory(src/python)
endif()
add_subdirectory(examples)

if(GARCIA_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  include(GoogleTest)
  add_subdirectory(tests)
endif()

if(GARCIA_BUILD_BENCH)
  find_package(benchmark REQUIRED)
  add_subdirectory(bench)
endif()

# cmake --install (binaries, data, plugin headers, CMake and pkg-config packages, man pages)
# and cpack (the Debian package).
include(cmake/GarciaInstall.cmake)
include(cmake/GarciaPackage.cmake)
