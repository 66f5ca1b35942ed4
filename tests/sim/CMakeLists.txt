# sim tests: model vs common, standing, free fall, bridge, closed-loop jumps (kept to a few seconds each).
# Tests with the real controller live in tests/sim/fsm/ and are defined by sim/CMakeLists.txt once the
# controller exists.
if(NOT TARGET jump_sim)
  return()
endif()
file(GLOB JUMP_SIM_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
foreach(test_source ${JUMP_SIM_TEST_SOURCES})
  get_filename_component(test_name ${test_source} NAME_WE)
  add_executable(sim_${test_name} ${test_source})
  target_link_libraries(sim_${test_name} PRIVATE jump::sim GTest::gtest_main)
  gtest_discover_tests(sim_${test_name} DISCOVERY_TIMEOUT 60)
endforeach()
