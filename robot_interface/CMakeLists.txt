# robot_interface: SocketCAN MIT motor drivers, the CAN robot bridge, a motor emulator and a CAN tool.
# Library jump_robot_interface (jump::robot_interface) depends on jump::common only; the emulator links the
# MuJoCo plant (jump::sim) when that target exists.
file(GLOB JUMP_CAN_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
if(JUMP_CAN_SOURCES)
  add_library(jump_robot_interface ${JUMP_CAN_SOURCES})
else()
  # Sources not there yet: an interface library keeps the configure step and the header usable.
  add_library(jump_robot_interface INTERFACE)
endif()
add_library(jump::robot_interface ALIAS jump_robot_interface)
if(JUMP_CAN_SOURCES)
  target_include_directories(jump_robot_interface PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
  target_link_libraries(jump_robot_interface PUBLIC jump::common PRIVATE Threads::Threads)
else()
  target_include_directories(jump_robot_interface INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/include)
  target_link_libraries(jump_robot_interface INTERFACE jump::common)
endif()
