# apps: the composition roots, the programs that combine several top-level libraries. Added by the top-level
# CMakeLists.txt after every library folder, so each target they link exists; each program is gated by the
# options of the libraries it needs, and links the optional ones the options enable.

# jump_ctrl (apps/jump_ctrl/): the controller process (jump::ctrl_process) on the back end chosen at run time:
# test (always), MuJoCo (JUMP_BUILD_SIM), SocketCAN (JUMP_BUILD_CAN); online planning with the planner
# (JUMP_BUILD_PLANNER), judged in MuJoCo when the sim is built too (online_plan_function.cpp).
add_executable(jump_ctrl jump_ctrl/jump_ctrl.cpp)
target_link_libraries(jump_ctrl PRIVATE jump::ctrl_process jump_cli)
if(JUMP_BUILD_SIM)
  target_link_libraries(jump_ctrl PRIVATE jump::sim)
  target_compile_definitions(jump_ctrl PRIVATE JUMP_CTRL_HAVE_SIM=1)
endif()
if(JUMP_BUILD_PLANNER)
  target_sources(jump_ctrl PRIVATE jump_ctrl/online_plan_function.cpp)
  target_link_libraries(jump_ctrl PRIVATE jump::planner)
  target_compile_definitions(jump_ctrl PRIVATE JUMP_CTRL_HAVE_PLANNER=1)
  if(JUMP_BUILD_SIM)
    target_link_libraries(jump_ctrl PRIVATE jump::sim_fsm)
  endif()
endif()
if(JUMP_BUILD_CAN)
  target_link_libraries(jump_ctrl PRIVATE jump::robot_interface)
  target_compile_definitions(jump_ctrl PRIVATE JUMP_CTRL_HAVE_CAN=1)
endif()
install(TARGETS jump_ctrl RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

# sim_jump (apps/sim_jump/): closed-loop jump runs in MuJoCo with the project's controller (jump::sim_fsm),
# certification and pictures; --online plans a task the library does not hold (jump::planner).
if(JUMP_BUILD_SIM)
  add_executable(sim_jump sim_jump/sim_jump.cpp)
  target_link_libraries(sim_jump PRIVATE jump::sim jump::sim_fsm jump::sim_render jump_cli yaml-cpp)
  if(JUMP_BUILD_PLANNER)
    target_link_libraries(sim_jump PRIVATE jump::planner)
    target_compile_definitions(sim_jump PRIVATE JUMP_SIM_HAVE_PLANNER=1)
  endif()
  install(TARGETS sim_jump RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
endif()

# jump_motor_emulator (apps/jump_motor_emulator/): the motors of jump::robot_interface on a CAN bus, driven
# by the MuJoCo plant (jump::sim_can) when the sim is built.
if(JUMP_BUILD_CAN)
  add_executable(jump_motor_emulator jump_motor_emulator/jump_motor_emulator.cpp)
  target_link_libraries(jump_motor_emulator PRIVATE jump::robot_interface jump_cli)
  if(JUMP_BUILD_SIM)
    target_link_libraries(jump_motor_emulator PRIVATE jump::sim_can)
    target_compile_definitions(jump_motor_emulator PRIVATE JUMP_HAVE_SIM=1)
  endif()
  install(TARGETS jump_motor_emulator RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
endif()
