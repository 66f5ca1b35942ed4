cmake_minimum_required(VERSION 3.20)
project(quadruped_jumping VERSION 0.1.0 LANGUAGES C CXX)

# Optimal jumping for a Mini Cheetah (Song, Yue et al., arXiv 2207.12002):
# offline planner + pre-motion library, FSM jump state, MuJoCo and SocketCAN back ends.

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)

option(JUMP_WARNINGS_AS_ERRORS "Treat compiler warnings in project code as errors" ON)
add_compile_options(-Wall -Wextra -Wpedantic)
if(JUMP_WARNINGS_AS_ERRORS)
  add_compile_options(-Werror)
endif()

# Source tree locations the binaries and tests use to find shipped configuration.
set(JUMP_CONFIG_DIR ${CMAKE_SOURCE_DIR}/config)
add_compile_definitions(JUMP_CONFIG_DIR="${JUMP_CONFIG_DIR}")

list(APPEND CMAKE_MODULE_PATH ${CMAKE_SOURCE_DIR}/cmake)
include(JumpDependencies)

enable_testing()

# One library target per top-level folder; dependencies are explicit:
# common <- planner, fsm_states, sim, robot_interface.
add_subdirectory(lcm-types)
add_subdirectory(common)
add_subdirectory(planner)
add_subdirectory(sim)
add_subdirectory(robot_interface)
add_subdirectory(fsm_states)
add_subdirectory(tests)
add_subdirectory(bench)
if(JUMP_BUILD_FUZZ)
  add_subdirectory(fuzz)  # libFuzzer harnesses under ASan + UBSan (clang only; scripts/fuzz.sh, docs/fuzzing.md)
endif()
