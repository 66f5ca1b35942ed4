# cmake --install: libraries, headers, programs, the shipped configuration and the CMake package
# quadruped_jump (find_package(quadruped_jump CONFIG), targets jump::*). Included last by the top-level
# CMakeLists.txt: every library target exists by then.
include(CMakePackageConfigHelpers)

set(JUMP_EXPORTED_TARGETS jump_common jump_fsm jump_lcm_types jump_cheetah_adapter jump_command_auth
                          jump_ctrl_process)
if(JUMP_BUILD_PLANNER)
  list(APPEND JUMP_EXPORTED_TARGETS jump_planner_lib jump_planner_study)
endif()
if(JUMP_BUILD_SIM)
  list(APPEND JUMP_EXPORTED_TARGETS jump_sim jump_sim_render jump_sim_fsm)
endif()
if(JUMP_BUILD_CAN)
  list(APPEND JUMP_EXPORTED_TARGETS jump_robot_interface)
endif()
if(JUMP_BUILD_SIM AND JUMP_BUILD_CAN)
  list(APPEND JUMP_EXPORTED_TARGETS jump_sim_can)
endif()

install(TARGETS ${JUMP_EXPORTED_TARGETS}
        EXPORT quadruped_jump_targets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
        RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR}
        INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(EXPORT quadruped_jump_targets
        NAMESPACE jump::
        FILE quadruped_jumpTargets.cmake
        DESTINATION ${JUMP_INSTALL_CMAKEDIR})

# The shipped configuration: <prefix>/share/quadruped_jump/config (jump::configDir()).
install(DIRECTORY ${JUMP_SOURCE_CONFIG_DIR}/ DESTINATION ${JUMP_INSTALL_DATADIR}/config)

configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/quadruped_jumpConfig.cmake.in
                              ${PROJECT_BINARY_DIR}/cmake/quadruped_jumpConfig.cmake
                              INSTALL_DESTINATION ${JUMP_INSTALL_CMAKEDIR}
                              PATH_VARS JUMP_INSTALL_DATADIR)
write_basic_package_version_file(${PROJECT_BINARY_DIR}/cmake/quadruped_jumpConfigVersion.cmake
                                 VERSION ${PROJECT_VERSION} COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/cmake/quadruped_jumpConfig.cmake
              ${PROJECT_BINARY_DIR}/cmake/quadruped_jumpConfigVersion.cmake
              ${PROJECT_SOURCE_DIR}/cmake/JumpFindLcm.cmake
              ${PROJECT_SOURCE_DIR}/cmake/JumpFindNLopt.cmake
        DESTINATION ${JUMP_INSTALL_CMAKEDIR})
