# The command line of every program (README "Command line"): the jump_cli helpers in-process (strict numbers,
# the parse wrapper's exit codes, the task flags, JSON text), then every binary as a process: --help and
# --version exit 0, a bad flag and a bad number exit 2, old spellings are refused; every --json output parses
# with python3 -m json.tool; jump_cmd with a bad mode, family or number publishes nothing (an LCM listener in a
# private network namespace). A few seconds in all.
add_executable(test_cli test_cli.cpp)
target_link_libraries(test_cli PRIVATE jump_cli jump::fsm GTest::gtest_main)
gtest_discover_tests(test_cli DISCOVERY_TIMEOUT 60)

set(_cli_programs $<TARGET_FILE:jump_ctrl> $<TARGET_FILE:jump_cmd>)
if(JUMP_BUILD_PLANNER)
  list(APPEND _cli_programs $<TARGET_FILE:jump_planner>)
endif()
if(JUMP_BUILD_SIM)
  list(APPEND _cli_programs $<TARGET_FILE:sim_jump> $<TARGET_FILE:sim_reference> $<TARGET_FILE:sim_contact_study>)
endif()
if(JUMP_BUILD_CAN)
  list(APPEND _cli_programs $<TARGET_FILE:jump_can_tool> $<TARGET_FILE:jump_motor_emulator>)
endif()
add_test(NAME cli_every_program
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/check_programs.sh ${PROJECT_VERSION} ${_cli_programs})
set_tests_properties(cli_every_program PROPERTIES TIMEOUT 120)

if(JUMP_BUILD_PLANNER AND JUMP_BUILD_SIM)
  add_test(NAME cli_json_outputs
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/check_json.sh $<TARGET_FILE_DIR:jump_planner>
                   ${PROJECT_SOURCE_DIR}/tests/sim/data ${CMAKE_CURRENT_BINARY_DIR}/json)
  set_tests_properties(cli_json_outputs PROPERTIES TIMEOUT 180)
endif()

add_test(NAME cli_jump_cmd_publishes_nothing
         COMMAND ${PROJECT_SOURCE_DIR}/tests/lcm/run_in_netns.sh bash ${CMAKE_CURRENT_SOURCE_DIR}/check_jump_cmd.sh
                 $<TARGET_FILE_DIR:jump_cmd> ${CMAKE_CURRENT_BINARY_DIR}/jump_cmd)
set_tests_properties(cli_jump_cmd_publishes_nothing PROPERTIES TIMEOUT 120)
