# LCM tests of the controller process: in-process over memq:// (gtest), and a two-process session inside a
# private network namespace driven by jump_cmd and scripts/jump_cmd.py, recorded by lcm-logger, replayed by
# lcm-logplayer and decoded by the Python client.
add_executable(test_lcm_process test_lcm_process.cpp)
target_link_libraries(test_lcm_process PRIVATE jump_ctrl_process GTest::gtest_main)
gtest_discover_tests(test_lcm_process DISCOVERY_TIMEOUT 60)

# jump_ctrl's real-time setup: lateness histogram, SCHED_FIFO / affinity / mlockall options, their config block.
add_executable(test_realtime test_realtime.cpp)
target_link_libraries(test_realtime PRIVATE jump_ctrl_process GTest::gtest_main)
gtest_discover_tests(test_realtime DISCOVERY_TIMEOUT 60)

# Online planning: the worker -> loop handoff (allocation-free loop side) and the process playing a plan.
add_executable(test_online_planning test_online_planning.cpp)
target_link_libraries(test_online_planning PRIVATE jump_ctrl_process jump_test_allocation_counter GTest::gtest_main)
gtest_discover_tests(test_online_planning DISCOVERY_TIMEOUT 60)

# The PyPI lcm package in a venv under the build tree (scripts/install_python_lcm.sh; needs PyPI once).
set(JUMP_LCM_VENV ${PROJECT_BINARY_DIR}/venv-lcm)
add_test(NAME lcm_python_venv COMMAND ${PROJECT_SOURCE_DIR}/scripts/install_python_lcm.sh ${JUMP_LCM_VENV})
set_tests_properties(lcm_python_venv PROPERTIES FIXTURES_SETUP lcm_python TIMEOUT 300)

add_test(NAME lcm_two_process_session
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run_in_netns.sh ${CMAKE_CURRENT_SOURCE_DIR}/two_process_session.sh
          $<TARGET_FILE_DIR:jump_ctrl> ${JUMP_LCM_VENV}/bin/python ${JUMP_LCM_PYTHON_DIR}
          ${CMAKE_CURRENT_BINARY_DIR}/two_process_session)
set_tests_properties(lcm_two_process_session PROPERTIES FIXTURES_REQUIRED lcm_python TIMEOUT 180)

# Command authentication and arming (docs/security.md): the MAC, the window, the replay filter, key files,
# and the process under each command policy.
add_executable(test_command_auth test_command_auth.cpp)
target_link_libraries(test_command_auth PRIVATE jump_ctrl_process GTest::gtest_main)
gtest_discover_tests(test_command_auth DISCOVERY_TIMEOUT 60)

# The done-when of authenticated commands: in a private network namespace, >= 10 000 forged, replayed and
# stale commands from another process while the robot stands armed, none accepted; signed jump_cmd and
# Python commands work; a jump without an arm is refused; key files with a wrong mode or format stop jump_ctrl.
add_test(NAME lcm_auth_session
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run_in_netns.sh ${CMAKE_CURRENT_SOURCE_DIR}/auth_session.sh
          $<TARGET_FILE_DIR:jump_ctrl> ${JUMP_LCM_VENV}/bin/python ${JUMP_LCM_PYTHON_DIR}
          ${CMAKE_CURRENT_BINARY_DIR}/auth_session)
set_tests_properties(lcm_auth_session PROPERTIES FIXTURES_REQUIRED lcm_python TIMEOUT 120)
