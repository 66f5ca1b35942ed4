# sim tests: model vs common, standing, free fall, bridge, closed-loop jumps (kept to a few seconds each).
# Tests with the real controller (jump_sim_fsm: sim + fsm_states) live in tests/sim/fsm/. Every executable links
# the MuJoCo warning guard (tests/support/mujoco_warning_guard.h): a test that raises a MuJoCo warning fails.
add_library(jump_test_mujoco_warning_guard OBJECT ${PROJECT_SOURCE_DIR}/tests/support/mujoco_warning_guard.cpp)
target_include_directories(jump_test_mujoco_warning_guard PUBLIC ${PROJECT_SOURCE_DIR}/tests/support)
target_link_libraries(jump_test_mujoco_warning_guard PUBLIC jump::sim GTest::gtest)
file(GLOB JUMP_SIM_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
foreach(test_source ${JUMP_SIM_TEST_SOURCES})
  get_filename_component(test_name ${test_source} NAME_WE)
  add_executable(sim_${test_name} ${test_source})
  target_link_libraries(sim_${test_name} PRIVATE jump_test_mujoco_warning_guard jump::sim GTest::gtest_main)
  target_compile_definitions(sim_${test_name} PRIVATE JUMP_SIM_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data")
  gtest_discover_tests(sim_${test_name} DISCOVERY_TIMEOUT 60)
endforeach()

file(GLOB JUMP_SIM_FSM_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/fsm/test_*.cpp)
foreach(test_source ${JUMP_SIM_FSM_TEST_SOURCES})
  get_filename_component(test_name ${test_source} NAME_WE)
  add_executable(sim_fsm_${test_name} ${test_source})
  target_link_libraries(sim_fsm_${test_name} PRIVATE jump_test_mujoco_warning_guard jump_sim_fsm GTest::gtest_main)
  target_compile_definitions(sim_fsm_${test_name} PRIVATE JUMP_SIM_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data")
  gtest_discover_tests(sim_fsm_${test_name} DISCOVERY_TIMEOUT 60)
endforeach()

# The MuJoCo plant behind the CAN motor emulator (jump_sim_can: sim + robot_interface).
if(JUMP_BUILD_CAN)
  add_executable(sim_can_test_mujoco_joint_plant ${CMAKE_CURRENT_SOURCE_DIR}/can/test_mujoco_joint_plant.cpp)
  target_link_libraries(sim_can_test_mujoco_joint_plant PRIVATE jump_test_mujoco_warning_guard jump_sim_can
                        GTest::gtest_main)
  gtest_discover_tests(sim_can_test_mujoco_joint_plant DISCOVERY_TIMEOUT 60)
endif()

# Stops during a jump (docs/controller.md): the runner drives the controller process (fsm_states/process) over an
# in-process LCM; the test and the study program sim_stop_study share it.
add_library(jump_stop_run STATIC ${CMAKE_CURRENT_SOURCE_DIR}/fsm/stop_run.cpp)
target_link_libraries(jump_stop_run PUBLIC jump_sim_fsm jump_ctrl_process)
target_link_libraries(sim_fsm_test_stop_during_jump PRIVATE jump_stop_run)
add_executable(sim_stop_study ${CMAKE_CURRENT_SOURCE_DIR}/fsm/stop_study.cpp)
target_link_libraries(sim_stop_study PRIVATE jump_stop_run)
target_compile_definitions(sim_stop_study PRIVATE JUMP_SIM_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data")

# Online planning (docs/library.md, "Online planning"): a two-entry front-jump library (fixture), sim_jump
# --online on a task between its entries, and jump_ctrl --backend sim driven by jump_cmd --online inside a
# private network namespace. The fixture is built with jump_planner, so these need the planner.
if(JUMP_BUILD_PLANNER)
  set(JUMP_ONLINE_LIBRARY ${CMAKE_CURRENT_BINARY_DIR}/online/library)
  add_test(NAME sim_online_library
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/online/build_library.sh $<TARGET_FILE_DIR:jump_planner> ${JUMP_ONLINE_LIBRARY})
  set_tests_properties(sim_online_library PROPERTIES FIXTURES_SETUP online_library TIMEOUT 300)
  add_test(NAME sim_online_sim_jump
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/online/sim_jump_online.sh $<TARGET_FILE_DIR:sim_jump> ${JUMP_ONLINE_LIBRARY})
  set_tests_properties(sim_online_sim_jump PROPERTIES FIXTURES_REQUIRED online_library TIMEOUT 180)
  add_test(NAME sim_online_jump_ctrl
    COMMAND ${PROJECT_SOURCE_DIR}/tests/lcm/run_in_netns.sh ${CMAKE_CURRENT_SOURCE_DIR}/online/jump_ctrl_online.sh
            $<TARGET_FILE_DIR:jump_ctrl> ${JUMP_ONLINE_LIBRARY} ${CMAKE_CURRENT_BINARY_DIR}/online/jump_ctrl
            ${PROJECT_BINARY_DIR}/venv-lcm/bin/python ${JUMP_LCM_PYTHON_DIR})
  # Alone: it compares the loop's overruns with and without planning, and its SCHED_IDLE worker plans only on CPU
  # time nothing else wants.
  set_tests_properties(sim_online_jump_ctrl PROPERTIES FIXTURES_REQUIRED "online_library;lcm_python" TIMEOUT 300
                       RUN_SERIAL TRUE)
endif()
