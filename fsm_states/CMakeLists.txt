# fsm_states: the jump controller (Cheetah-Software-style ControlFSM with FSM_State_Jump), its LCM process
# jump_ctrl and the command tool jump_cmd, and the Cheetah-Software adapter (cheetah_software_adapter/,
# docs/plugin.md). The library depends on jump::common only; the apps add LCM and the back ends the options
# enable (JUMP_BUILD_SIM, JUMP_BUILD_CAN).
file(GLOB JUMP_FSM_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(jump_fsm ${JUMP_FSM_SOURCES})
add_library(jump::fsm ALIAS jump_fsm)
set_target_properties(jump_fsm PROPERTIES EXPORT_NAME fsm)
target_compile_features(jump_fsm PUBLIC cxx_std_17)
target_include_directories(jump_fsm PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
                                           $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(jump_fsm PUBLIC jump::common)
install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})

add_subdirectory(app)
add_subdirectory(cheetah_software_adapter)
