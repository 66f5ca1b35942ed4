# jump_cmd: shell commands to the controller process over LCM (signed with jump::command_auth). It links only
# this folder's libraries and jump_cli; jump_ctrl, which adds the back ends, is in apps/jump_ctrl/.
add_executable(jump_cmd jump_cmd.cpp)
target_link_libraries(jump_cmd PRIVATE jump_ctrl_process jump_cli)
install(TARGETS jump_cmd RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
