# robot_interface: SocketCAN MIT motor drivers, the CAN robot bridge, a motor emulator and a CAN tool
# (docs/can-wiring.md). Library jump_robot_interface (jump::robot_interface) depends on jump::common only;
# the emulator program adds the MuJoCo plant (jump::sim_can, sim/can/) when JUMP_BUILD_SIM is on.
file(GLOB JUMP_CAN_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(jump_robot_interface ${JUMP_CAN_SOURCES})
add_library(jump::robot_interface ALIAS jump_robot_interface)
set_target_properties(jump_robot_interface PROPERTIES EXPORT_NAME robot_interface)
target_compile_features(jump_robot_interface PUBLIC cxx_std_17)
target_include_directories(jump_robot_interface PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
                                                       $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(jump_robot_interface PUBLIC jump::common PRIVATE yaml-cpp)
install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})

add_executable(jump_can_tool app/jump_can_tool.cpp)
target_link_libraries(jump_can_tool PRIVATE jump::robot_interface jump_cli)

add_executable(jump_motor_emulator app/jump_motor_emulator.cpp)
target_link_libraries(jump_motor_emulator PRIVATE jump::robot_interface jump_cli)
if(JUMP_BUILD_SIM)
  target_link_libraries(jump_motor_emulator PRIVATE jump::sim_can)
  target_compile_definitions(jump_motor_emulator PRIVATE JUMP_HAVE_SIM=1)
endif()
install(TARGETS jump_can_tool jump_motor_emulator RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
