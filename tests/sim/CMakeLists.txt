# sim tests: model vs common, standing, free fall, bridge, closed-loop jumps (kept to a few seconds each).
# Tests with the real controller (jump_sim_fsm: sim + fsm_states) live in tests/sim/fsm/.
file(GLOB JUMP_SIM_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
foreach(test_source ${JUMP_SIM_TEST_SOURCES})
  get_filename_component(test_name ${test_source} NAME_WE)
  add_executable(sim_${test_name} ${test_source})
  target_link_libraries(sim_${test_name} PRIVATE jump::sim GTest::gtest_main)
  target_compile_definitions(sim_${test_name} PRIVATE JUMP_SIM_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data")
  gtest_discover_tests(sim_${test_name} DISCOVERY_TIMEOUT 60)
endforeach()

file(GLOB JUMP_SIM_FSM_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/fsm/test_*.cpp)
foreach(test_source ${JUMP_SIM_FSM_TEST_SOURCES})
  get_filename_component(test_name ${test_source} NAME_WE)
  add_executable(sim_fsm_${test_name} ${test_source})
  target_link_libraries(sim_fsm_${test_name} PRIVATE jump_sim_fsm GTest::gtest_main)
  target_compile_definitions(sim_fsm_${test_name} PRIVATE JUMP_SIM_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data")
  gtest_discover_tests(sim_fsm_${test_name} DISCOVERY_TIMEOUT 60)
endforeach()
