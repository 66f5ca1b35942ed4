# fsm_states: the jump controller (Cheetah-Software-style ControlFSM with FSM_State_Jump, jump::fsm), the
# controller process libraries around it (process/: jump::ctrl_process, jump::command_auth, over LCM), the
# command tool jump_cmd (app/) and the Cheetah-Software adapter (cheetah_software_adapter/, docs/plugin.md).
# Everything here depends on jump::common and LCM only; the program jump_ctrl, which adds the back ends the
# options enable (sim, CAN, planner), is a composition root in apps/jump_ctrl/.
file(GLOB JUMP_FSM_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(jump_fsm ${JUMP_FSM_SOURCES})
add_library(jump::fsm ALIAS jump_fsm)
set_target_properties(jump_fsm PROPERTIES EXPORT_NAME fsm)
target_compile_features(jump_fsm PUBLIC cxx_std_17)
target_include_directories(jump_fsm PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
                                           $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(jump_fsm PUBLIC jump::common)
install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})

add_subdirectory(process)
add_subdirectory(app)
add_subdirectory(cheetah_software_adapter)
