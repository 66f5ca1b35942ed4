# The controller process as libraries (headers in include/jump_ctrl/, installed as such): jump::ctrl_process is
# the LCM process around jump::fsm (configuration, messages, the loop, online planning worker, arming,
# real-time setup), so tests/lcm can drive it in-process over memq:// and other programs can run the
# controller process in their own; the program jump_ctrl (apps/jump_ctrl/) wires it to the back ends. Command
# authentication (HMAC over the LCM command types, key files) is its own library, jump::command_auth: a
# command sender links it without the controller.
add_library(jump_command_auth STATIC src/command_auth.cpp)
add_library(jump::command_auth ALIAS jump_command_auth)
set_target_properties(jump_command_auth PROPERTIES EXPORT_NAME command_auth)
target_compile_features(jump_command_auth PUBLIC cxx_std_17)
target_include_directories(jump_command_auth PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
                                                    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(jump_command_auth PUBLIC jump::lcm_types PRIVATE PkgConfig::SODIUM)

add_library(jump_ctrl_process STATIC src/process_config.cpp src/lcm_messages.cpp src/controller_process.cpp
            src/controller_process_online.cpp src/online_planning.cpp src/arming.cpp src/realtime.cpp)
add_library(jump::ctrl_process ALIAS jump_ctrl_process)
set_target_properties(jump_ctrl_process PROPERTIES EXPORT_NAME ctrl_process)
target_include_directories(jump_ctrl_process PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
                                                    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(jump_ctrl_process PUBLIC jump::fsm jump::lcm_types jump::command_auth lcm::lcm
                      PRIVATE yaml-cpp Threads::Threads)
install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
