# Every third-party dependency comes from Debian bookworm packages (scripts/install_deps.sh). Only what the
# enabled options need is looked for. cmake/quadruped_jumpConfig.cmake.in finds the same ones for users of
# the installed package (keep the two in step).
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(Threads REQUIRED)
# Header-only, for the programs' command lines (jump_cli, common/CMakeLists.txt): CLI11 (libcli11-dev) and
# nlohmann-json (nlohmann-json3-dev). Build dependencies only: no installed header includes them.
find_package(CLI11 CONFIG REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
if(JUMP_BUILD_TESTS)
  find_package(GTest REQUIRED)
endif()
if(JUMP_BUILD_BENCH)
  find_package(benchmark REQUIRED)
endif()

if(JUMP_BUILD_PLANNER)
  include(JumpFindNLopt)
endif()

if(JUMP_BUILD_SIM)
  # MuJoCo 2.2.2 (libmujoco-dev): its config needs OpenGL and lists libqhull_r's include dir.
  find_package(mujoco REQUIRED)
endif()

# LCM 1.3 has no CMake config: headers + library (cmake/JumpFindLcm.cmake, shipped with the package).
include(JumpFindLcm)
find_program(LCM_GEN lcm-gen REQUIRED)

# libsodium (libsodium-dev): HMAC-SHA-256 of the LCM commands and the key generator (docs/security.md).
find_package(PkgConfig REQUIRED)
pkg_check_modules(SODIUM REQUIRED IMPORTED_TARGET libsodium)
