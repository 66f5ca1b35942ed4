# sim: MuJoCo 2.2 Mini Cheetah generated from jump::RobotModel, the MuJoCo RobotBridge, closed-loop jump
# runs, certification and offscreen pictures (docs/simulation.md).
file(GLOB JUMP_SIM_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
if(NOT JUMP_SIM_SOURCES)
  return()
endif()
add_library(jump_sim ${JUMP_SIM_SOURCES})
add_library(jump::sim ALIAS jump_sim)
target_include_directories(jump_sim PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(jump_sim PUBLIC jump::common mujoco::mujoco PRIVATE yaml-cpp)

# Offscreen rendering (EGL surfaceless or OSMesa through Mesa), a separate library so that users of the
# plant do not link GL.
file(GLOB JUMP_SIM_RENDER_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/render/*.cpp)
if(JUMP_SIM_RENDER_SOURCES)
  find_package(OpenGL REQUIRED COMPONENTS OpenGL EGL)
  find_package(ZLIB REQUIRED)
  add_library(jump_sim_render ${JUMP_SIM_RENDER_SOURCES})
  target_link_libraries(jump_sim_render PUBLIC jump::sim PRIVATE OpenGL::EGL OpenGL::OpenGL ZLIB::ZLIB)
endif()

# The adapter to the project's controller (fsm_states, configured after sim: a target named in
# target_link_libraries is resolved when the build is generated, so the order of add_subdirectory does not
# matter) and the apps. The closed-loop tests with the controller are in tests/sim/CMakeLists.txt.
add_library(jump_sim_fsm ${CMAKE_CURRENT_SOURCE_DIR}/fsm/fsm_loop_controller.cpp)
target_link_libraries(jump_sim_fsm PUBLIC jump::sim jump::fsm)
target_compile_definitions(jump_sim_fsm PUBLIC JUMP_SIM_HAVE_FSM=1)
file(GLOB JUMP_SIM_APP_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/app/*.cpp)
foreach(app_source ${JUMP_SIM_APP_SOURCES})
  get_filename_component(app_name ${app_source} NAME_WE)
  add_executable(${app_name} ${app_source})
  target_link_libraries(${app_name} PRIVATE jump::sim jump_sim_fsm yaml-cpp)
  if(TARGET jump_sim_render)
    target_link_libraries(${app_name} PRIVATE jump_sim_render)
  endif()
endforeach()
