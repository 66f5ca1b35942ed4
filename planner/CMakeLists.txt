# planner: jump formulation, fitness, optimisers (hand-written DE, NLopt adapters), library builder.
# Sources are globbed: planner/src/*.cpp form the library, planner/app/*.cpp the thin jump_planner binary.
file(GLOB JUMP_PLANNER_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
if(NOT JUMP_PLANNER_SOURCES)
  return()  # nothing to build yet
endif()
add_library(jump_planner_lib ${JUMP_PLANNER_SOURCES})
add_library(jump::planner ALIAS jump_planner_lib)
target_include_directories(jump_planner_lib PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(jump_planner_lib PUBLIC jump::common PRIVATE NLopt::nlopt_cxx Threads::Threads yaml-cpp)

file(GLOB JUMP_PLANNER_APP_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/app/*.cpp)
if(JUMP_PLANNER_APP_SOURCES)
  add_executable(jump_planner ${JUMP_PLANNER_APP_SOURCES})
  target_link_libraries(jump_planner PRIVATE jump::planner yaml-cpp Threads::Threads)
endif()
