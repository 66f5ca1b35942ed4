cmake_minimum_required(VERSION 3.20...3.28)
project(quadruped_jumping VERSION 0.1.0 LANGUAGES C CXX)

# Optimal jumping for a Mini Cheetah (Song, Yue et al., arXiv 2207.12002):
# offline planner + pre-motion library, FSM jump state, MuJoCo and SocketCAN back ends.
# Installs as the CMake package quadruped_jump (find_package(quadruped_jump CONFIG), targets jump::*,
# docs/plugin.md); usable as a subproject (add_subdirectory / FetchContent) too.

# Top-level build or subproject (PROJECT_IS_TOP_LEVEL needs CMake 3.21; this works from 3.20).
if(CMAKE_SOURCE_DIR STREQUAL PROJECT_SOURCE_DIR)
  set(JUMP_IS_TOP_LEVEL ON)
else()
  set(JUMP_IS_TOP_LEVEL OFF)
endif()

# The controller library (jump::common, jump::fsm, the LCM types and jump_ctrl) is always built; the rest is
# optional. Every option defaults to ON for a top-level build and OFF inside another project.
option(JUMP_BUILD_PLANNER "Build the planner (jump::planner, jump_planner; needs NLopt)" ${JUMP_IS_TOP_LEVEL})
option(JUMP_BUILD_SIM "Build the MuJoCo simulation (jump::sim, sim_jump, ...; needs MuJoCo, OpenGL)" ${JUMP_IS_TOP_LEVEL})
option(JUMP_BUILD_CAN "Build the SocketCAN robot interface (jump::robot_interface, jump_can_tool)" ${JUMP_IS_TOP_LEVEL})
option(JUMP_BUILD_TESTS "Build the tests and register them with ctest (needs GoogleTest)" ${JUMP_IS_TOP_LEVEL})
option(JUMP_BUILD_BENCH "Build the Google Benchmark executables" ${JUMP_IS_TOP_LEVEL})
option(JUMP_WARNINGS_AS_ERRORS "Treat compiler warnings in project code as errors" ${JUMP_IS_TOP_LEVEL})

if(JUMP_IS_TOP_LEVEL)
  set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
  if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
    set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
  endif()
endif()
# C++17 is a per-target requirement (target_compile_features(... cxx_std_17), PUBLIC on every library) so
# that a parent project keeps its own CMAKE_CXX_STANDARD; no GNU extensions in our targets (with the policies
# of CMake >= 3.22, CMP0128, this passes -std=c++17 even where the compiler's default is gnu++17).
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/lib)
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/lib)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)

# Directory scope: our targets only, never a parent project's.
add_compile_options(-Wall -Wextra -Wpedantic)
if(JUMP_WARNINGS_AS_ERRORS)
  add_compile_options(-Werror)
endif()

include(GNUInstallDirs)
# Shipped configuration: read at run time through jump::configDir() (common/include/jump/config_dir.h):
# installed to <prefix>/share/quadruped_jump/config; the build tree reads the source tree's config/.
set(JUMP_SOURCE_CONFIG_DIR ${PROJECT_SOURCE_DIR}/config)
set(JUMP_INSTALL_DATADIR ${CMAKE_INSTALL_DATADIR}/quadruped_jump)
set(JUMP_INSTALL_CMAKEDIR ${CMAKE_INSTALL_LIBDIR}/cmake/quadruped_jump)

list(APPEND CMAKE_MODULE_PATH ${PROJECT_SOURCE_DIR}/cmake)
include(JumpDependencies)

if(JUMP_BUILD_TESTS)
  enable_testing()
endif()

# One library folder per part, each added after the folders it links: common <- planner, fsm_states,
# robot_interface, sim (sim's adapters jump::sim_fsm and jump::sim_can also link fsm_states and
# robot_interface). The programs that combine several folders (jump_ctrl, sim_jump, jump_motor_emulator) are
# composition roots in apps/, added after every library folder.
add_subdirectory(lcm-types)
add_subdirectory(common)
add_subdirectory(fsm_states)
if(JUMP_BUILD_PLANNER)
  add_subdirectory(planner)
endif()
if(JUMP_BUILD_CAN)
  add_subdirectory(robot_interface)
endif()
if(JUMP_BUILD_SIM)
  add_subdirectory(sim)
endif()
add_subdirectory(apps)
if(JUMP_BUILD_TESTS)
  add_subdirectory(tests)
endif()
if(JUMP_BUILD_BENCH)
  add_subdirectory(bench)
endif()

option(JUMP_BUILD_FUZZ "libFuzzer harnesses under ASan + UBSan (clang only; scripts/fuzz.sh, docs/fuzzing.md)" OFF)
if(JUMP_BUILD_FUZZ)
  add_subdirectory(fuzz)
endif()

include(JumpInstall)
