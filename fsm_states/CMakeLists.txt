# fsm_states: the jump controller (Cheetah-Software-style ControlFSM with FSM_State_Jump), its LCM process
# jump_ctrl and the command tool jump_cmd. Library depends on jump::common only; the apps add LCM and the
# optional back ends (jump::sim, jump::robot_interface) when those targets exist.
file(GLOB JUMP_FSM_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
if(NOT JUMP_FSM_SOURCES)
  message(STATUS "fsm_states: no sources yet, skipping")
  return()
endif()
add_library(jump_fsm ${JUMP_FSM_SOURCES})
add_library(jump::fsm ALIAS jump_fsm)
target_include_directories(jump_fsm PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(jump_fsm PUBLIC jump::common)

if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/app/CMakeLists.txt)
  add_subdirectory(app)
endif()
