# sim: MuJoCo 2.2 Mini Cheetah generated from jump::RobotModel, the MuJoCo RobotBridge, closed-loop jump
# runs, certification and offscreen pictures (docs/simulation.md).
file(GLOB JUMP_SIM_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
if(NOT JUMP_SIM_SOURCES)
  return()
endif()
add_library(jump_sim ${JUMP_SIM_SOURCES})
add_library(jump::sim ALIAS jump_sim)
target_include_directories(jump_sim PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(jump_sim PUBLIC jump::common mujoco::mujoco PRIVATE yaml-cpp)

file(GLOB JUMP_SIM_APP_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/app/*.cpp)
foreach(app_source ${JUMP_SIM_APP_SOURCES})
  get_filename_component(app_name ${app_source} NAME_WE)
  add_executable(${app_name} ${app_source})
  target_link_libraries(${app_name} PRIVATE jump::sim)
endforeach()
