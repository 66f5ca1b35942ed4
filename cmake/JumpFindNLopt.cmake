# NLopt ships two configs; the C one lacks AGS/StoGO. Use the C++ one explicitly. Used by the build and by
# the installed package's config (jump::planner links NLopt::nlopt_cxx).
if(NOT TARGET NLopt::nlopt_cxx)
  find_package(NLopt REQUIRED CONFIG NAMES NLopt
    PATHS /usr/lib/${CMAKE_LIBRARY_ARCHITECTURE}/cmake/nlopt_cxx NO_DEFAULT_PATH)
endif()
if(NOT TARGET NLopt::nlopt_cxx)
  message(FATAL_ERROR "NLopt C++ library (libnlopt-cxx-dev) not found")
endif()
