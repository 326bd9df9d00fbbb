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

# Where the models live, compiled into the binaries as the default search path.
set(GARCIA_MODELS_DIR "${CMAKE_SOURCE_DIR}/models")

# Libraries, one per layer; dependencies point down (cli -> episode -> agents -> net/physics -> core).
add_subdirectory(src/core)
add_subdirectory(src/physics)
add_subdirectory(src/net)
add_subdirectory(src/agents)
add_subdirectory(src/render)
add_subdirectory(src/episode)
add_subdirectory(src/cli)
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
