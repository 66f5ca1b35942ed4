# common: robot model, kinematics, dynamics, task, trajectory and library formats. Depends on nothing of ours.
add_library(jump_common
  src/robot_model.cpp
  src/leg_kinematics.cpp
  src/srb_dynamics.cpp
  src/jump_task.cpp
  src/trajectory.cpp
  src/library_index.cpp
  src/crc32.cpp
  src/atomic_file.cpp
)
add_library(jump::common ALIAS jump_common)
target_include_directories(jump_common PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(jump_common PUBLIC Eigen3::Eigen yaml-cpp)
