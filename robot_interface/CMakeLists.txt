# robot_interface: SocketCAN MIT motor drivers, the CAN robot bridge, a motor emulator and a CAN tool
# (docs/can-wiring.md). Library jump_robot_interface (jump::robot_interface) depends on jump::common only.
# The program jump_motor_emulator, which adds the MuJoCo plant (jump::sim_can, sim/can/) when JUMP_BUILD_SIM
# is on, is a composition root in apps/jump_motor_emulator/.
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
install(TARGETS jump_can_tool RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
