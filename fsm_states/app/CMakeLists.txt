# jump_ctrl (the controller process) and jump_cmd (shell commands), over LCM. The process code is a library,
# jump::ctrl_process, so tests/lcm can drive it in-process over memq:// and other programs can run the controller
# process in their own. Command authentication (HMAC over the LCM command types, key files) is its own library,
# jump::command_auth: a command sender links it without the controller. Both are installed (headers in
# include/jump_ctrl/).
add_library(jump_command_auth STATIC command_auth.cpp)
add_library(jump::command_auth ALIAS jump_command_auth)
set_target_properties(jump_command_auth PROPERTIES EXPORT_NAME command_auth)
target_compile_features(jump_command_auth PUBLIC cxx_std_17)
target_include_directories(jump_command_auth PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
                                                    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(jump_command_auth PUBLIC jump::lcm_types PRIVATE PkgConfig::SODIUM)

add_library(jump_ctrl_process STATIC process_config.cpp lcm_messages.cpp controller_process.cpp
            controller_process_online.cpp online_planning.cpp arming.cpp realtime.cpp)
add_library(jump::ctrl_process ALIAS jump_ctrl_process)
set_target_properties(jump_ctrl_process PROPERTIES EXPORT_NAME ctrl_process)
target_include_directories(jump_ctrl_process PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
                                                    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(jump_ctrl_process PUBLIC jump::fsm jump::lcm_types jump::command_auth lcm::lcm
                      PRIVATE yaml-cpp Threads::Threads)
install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})

add_executable(jump_ctrl jump_ctrl.cpp)
target_link_libraries(jump_ctrl PRIVATE jump_ctrl_process jump_cli)
# The back ends the options build.
if(JUMP_BUILD_SIM)
  target_link_libraries(jump_ctrl PRIVATE jump::sim)
  target_compile_definitions(jump_ctrl PRIVATE JUMP_CTRL_HAVE_SIM=1)
endif()
# Online planning (online_plan_function.cpp): the planner, and with the sim back end the MuJoCo judge.
if(JUMP_BUILD_PLANNER)
  target_sources(jump_ctrl PRIVATE online_plan_function.cpp)
  target_link_libraries(jump_ctrl PRIVATE jump::planner)
  target_compile_definitions(jump_ctrl PRIVATE JUMP_CTRL_HAVE_PLANNER=1)
  if(JUMP_BUILD_SIM)
    target_link_libraries(jump_ctrl PRIVATE jump_sim_fsm)
  endif()
endif()
if(JUMP_BUILD_CAN)
  target_link_libraries(jump_ctrl PRIVATE jump::robot_interface)
  target_compile_definitions(jump_ctrl PRIVATE JUMP_CTRL_HAVE_CAN=1)
endif()

add_executable(jump_cmd jump_cmd.cpp)
target_link_libraries(jump_cmd PRIVATE jump_ctrl_process jump_cli)
install(TARGETS jump_ctrl jump_cmd RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
