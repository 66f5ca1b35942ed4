# sim: MuJoCo 2.2 Mini Cheetah generated from jump::RobotModel, the MuJoCo RobotBridge, closed-loop jump
# runs, certification and offscreen pictures (docs/simulation.md).
file(GLOB JUMP_SIM_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(jump_sim ${JUMP_SIM_SOURCES})
add_library(jump::sim ALIAS jump_sim)
set_target_properties(jump_sim PROPERTIES EXPORT_NAME sim)
target_compile_features(jump_sim PUBLIC cxx_std_17)
target_include_directories(jump_sim PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
                                           $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(jump_sim PUBLIC jump::common mujoco::mujoco PRIVATE yaml-cpp
                      $<BUILD_INTERFACE:nlohmann_json::nlohmann_json>)
install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})

# Offscreen rendering (EGL surfaceless or OSMesa through Mesa), a separate library so that users of the
# plant do not link GL.
find_package(OpenGL REQUIRED COMPONENTS OpenGL EGL)
find_package(ZLIB REQUIRED)
file(GLOB JUMP_SIM_RENDER_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/render/*.cpp)
add_library(jump_sim_render ${JUMP_SIM_RENDER_SOURCES})
add_library(jump::sim_render ALIAS jump_sim_render)
set_target_properties(jump_sim_render PROPERTIES EXPORT_NAME sim_render)
target_link_libraries(jump_sim_render PUBLIC jump::sim PRIVATE OpenGL::EGL OpenGL::OpenGL ZLIB::ZLIB)

# The adapter to the project's controller (jump::fsm), for sim_jump, jump_ctrl and the tests. The closed-loop tests with the controller
# are in tests/sim/CMakeLists.txt.
add_library(jump_sim_fsm ${CMAKE_CURRENT_SOURCE_DIR}/fsm/fsm_loop_controller.cpp)
add_library(jump::sim_fsm ALIAS jump_sim_fsm)
set_target_properties(jump_sim_fsm PROPERTIES EXPORT_NAME sim_fsm)
target_link_libraries(jump_sim_fsm PUBLIC jump::sim jump::fsm)
target_compile_definitions(jump_sim_fsm PUBLIC JUMP_SIM_HAVE_FSM=1)
# The adapter to the CAN motor emulator (jump::can::JointPlant, robot_interface/): the MuJoCo plant behind
# jump_motor_emulator.
if(JUMP_BUILD_CAN)
  add_library(jump_sim_can ${CMAKE_CURRENT_SOURCE_DIR}/can/mujoco_joint_plant.cpp)
  add_library(jump::sim_can ALIAS jump_sim_can)
  set_target_properties(jump_sim_can PROPERTIES EXPORT_NAME sim_can)
  target_link_libraries(jump_sim_can PUBLIC jump::sim jump::robot_interface)
endif()

# sim/app/*.cpp: the programs on jump::sim alone (sim_reference, sim_contact_study). sim_jump, which adds the
# controller and the planner, is a composition root in apps/sim_jump/.
file(GLOB JUMP_SIM_APP_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/app/*.cpp)
set(JUMP_SIM_APPS)
foreach(app_source ${JUMP_SIM_APP_SOURCES})
  get_filename_component(app_name ${app_source} NAME_WE)
  add_executable(${app_name} ${app_source})
  target_link_libraries(${app_name} PRIVATE jump::sim jump_cli)
  list(APPEND JUMP_SIM_APPS ${app_name})
endforeach()
install(TARGETS ${JUMP_SIM_APPS} RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
