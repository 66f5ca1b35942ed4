# common: robot model, kinematics, dynamics, task, trajectory and library formats. Depends on nothing of ours.
file(GLOB JUMP_COMMON_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(jump_common ${JUMP_COMMON_SOURCES})
add_library(jump::common ALIAS jump_common)
set_target_properties(jump_common PROPERTIES EXPORT_NAME common)
target_compile_features(jump_common PUBLIC cxx_std_17)
target_include_directories(jump_common PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
                                              $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(jump_common PUBLIC Eigen3::Eigen yaml-cpp)
# The build tree's configuration (step 5 of jump::configDir()); installed binaries and users of the installed
# package find the installed share directory instead.
set_property(SOURCE ${CMAKE_CURRENT_SOURCE_DIR}/src/config_dir.cpp APPEND PROPERTY
             COMPILE_DEFINITIONS JUMP_SOURCE_CONFIG_DIR="${JUMP_SOURCE_CONFIG_DIR}")
install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
