# common: robot model, kinematics, dynamics, task, trajectory and library formats. Depends on nothing of ours.
file(GLOB JUMP_COMMON_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(jump_common ${JUMP_COMMON_SOURCES})
add_library(jump::common ALIAS jump_common)
target_include_directories(jump_common PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(jump_common PUBLIC Eigen3::Eigen yaml-cpp)
