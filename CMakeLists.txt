cmake_minimum_required(VERSION 3.25)
project(pitch VERSION 0.1.0 LANGUAGES CXX)

# pitch: a Box2D robot-soccer simulator for tabular reinforcement learning.
# One library target per module (docs/architecture.md); tools link them.

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(PITCH_BUILD_TESTS "Build the GoogleTest suite" ON)
option(PITCH_BUILD_BENCH "Build the pitch-bench benchmark program" ON)
option(PITCH_FUZZ "Build the libFuzzer targets (clang only; tools/fuzz/run.sh)" OFF)
option(PITCH_BUILD_PYTHON "Build the Python module `pitch` (tools/python, docs/python.md)" ON)

add_compile_options(-Wall -Wextra)
# The Python extension module links the static module libraries into a shared object.
if(PITCH_BUILD_PYTHON)
  set(CMAKE_POSITION_INDEPENDENT_CODE ON)
endif()
# GCC 12's -Wrestrict misfires inside libstdc++ on `"literal" + std::string` at -O2
# (GCC bug 105329, fixed in 13); it flags no code of ours.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
  add_compile_options(-Wno-restrict)
endif()

find_package(PkgConfig REQUIRED)
find_package(box2d CONFIG REQUIRED)
find_package(Eigen3 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(PNG REQUIRED)
find_package(Freetype REQUIRED)
find_package(CLI11 CONFIG REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(Boost 1.74 REQUIRED)
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
find_package(MPI COMPONENTS CXX QUIET)

# The git revision, recorded in every run's manifest.json.
execute_process(COMMAND git rev-parse --short HEAD WORKING_DIRECTORY ${CMAKE_SOURCE_DIR}
                OUTPUT_VARIABLE PITCH_GIT_REVISION OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
if(NOT PITCH_GIT_REVISION)
  set(PITCH_GIT_REVISION "unknown")
endif()

add_subdirectory(learning)
add_subdirectory(sim)
add_subdirectory(render)
add_subdirectory(agents)
add_subdirectory(worlds)
add_subdirectory(tools)
if(PITCH_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "PITCH_FUZZ=ON needs clang (libFuzzer): use tools/fuzz/run.sh")
  endif()
  add_subdirectory(tools/fuzz)
endif()

if(PITCH_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  include(GoogleTest)
  add_subdirectory(tests)
endif()
