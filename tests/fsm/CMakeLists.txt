# Controller tests (fsm_states/): no MuJoCo, no network; the test back end is jump::fsm::TestRobotBridge.
add_library(jump_fsm_test_support STATIC fsm_test_support.cpp)
target_link_libraries(jump_fsm_test_support PUBLIC jump::fsm GTest::gtest)

foreach(name test_fsm_transitions test_jump_math test_jump_commands test_jump_e2e test_controller_config
             test_takeoff_odometry test_obstacle_flight_clock test_stance_retarget test_stance_feedback
             test_landing_clearance)
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE jump_fsm_test_support GTest::gtest_main)
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60)
endforeach()

# The allocation counter replaces global operator new: its own binary.
add_executable(test_run_allocations test_run_allocations.cpp)
target_link_libraries(test_run_allocations PRIVATE jump_test_allocation_counter jump_fsm_test_support GTest::gtest_main)
gtest_discover_tests(test_run_allocations DISCOVERY_TIMEOUT 60)

# The controller against MuJoCo (JUMP_BUILD_SIM).
if(JUMP_BUILD_SIM)
  add_executable(test_mujoco_landing test_mujoco_landing.cpp)
  target_link_libraries(test_mujoco_landing PRIVATE jump_test_mujoco_warning_guard jump::fsm jump::sim GTest::gtest_main)
  gtest_discover_tests(test_mujoco_landing DISCOVERY_TIMEOUT 60)
endif()
