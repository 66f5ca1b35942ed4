# Every third-party dependency comes from Debian bookworm packages (scripts/install_deps.sh).
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(Threads REQUIRED)
find_package(GTest REQUIRED)
find_package(benchmark REQUIRED)

# NLopt ships two configs; the C one lacks AGS/StoGO. Use the C++ one explicitly.
find_package(NLopt REQUIRED CONFIG NAMES NLopt
  PATHS /usr/lib/${CMAKE_LIBRARY_ARCHITECTURE}/cmake/nlopt_cxx NO_DEFAULT_PATH)
if(NOT TARGET NLopt::nlopt_cxx)
  message(FATAL_ERROR "NLopt C++ library (libnlopt-cxx-dev) not found")
endif()

# MuJoCo 2.2.2 (libmujoco-dev): its config needs OpenGL and lists libqhull_r's include dir.
find_package(mujoco REQUIRED)

# LCM 1.3 has no CMake config: headers + library.
find_path(LCM_INCLUDE_DIR lcm/lcm-cpp.hpp REQUIRED)
find_library(LCM_LIBRARY lcm REQUIRED)
find_program(LCM_GEN lcm-gen REQUIRED)
if(NOT TARGET lcm::lcm)
  add_library(lcm::lcm UNKNOWN IMPORTED)
  set_target_properties(lcm::lcm PROPERTIES
    IMPORTED_LOCATION ${LCM_LIBRARY}
    INTERFACE_SYSTEM_INCLUDE_DIRECTORIES ${LCM_INCLUDE_DIR})
endif()

# libsodium (libsodium-dev): HMAC-SHA-256 of the LCM commands and the key generator (docs/security.md).
find_package(PkgConfig REQUIRED)
pkg_check_modules(SODIUM REQUIRED IMPORTED_TARGET libsodium)
