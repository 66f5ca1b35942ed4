# Robot-interface tests. Host tests need no CAN. The in-guest tests (test_can_guest, the can-utils peer
# scripts, the jump over CAN) run through scripts/can/run_hil.sh, which boots a stock Debian kernel under qemu
# with vcan (or runs natively when this kernel has CAN) and fails loudly when it cannot.
add_executable(test_can_host test_can_host.cpp)
target_link_libraries(test_can_host PRIVATE jump::robot_interface GTest::gtest_main)
# The shipped controller's gain limits against the shipped motor models.
target_link_libraries(test_can_host PRIVATE jump::fsm)
target_compile_definitions(test_can_host PRIVATE JUMP_HAVE_FSM=1)
gtest_discover_tests(test_can_host DISCOVERY_TIMEOUT 60)

if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/test_can_guest.cpp)
  # Needs vcan0..vcan4: only run inside the guest (not discovered on the host).
  add_executable(test_can_guest test_can_guest.cpp)
  target_link_libraries(test_can_guest PRIVATE jump::robot_interface jump::fsm GTest::gtest_main Threads::Threads)
  target_compile_definitions(test_can_guest PRIVATE JUMP_HAVE_FSM=1)
endif()

set(JUMP_CAN_JUMP_TEST OFF)
if(JUMP_BUILD_SIM AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/test_can_jump.cpp)
  set(JUMP_CAN_JUMP_TEST ON)
  # A whole jump over CAN against the MuJoCo plant behind jump_motor_emulator: guest only.
  add_executable(test_can_jump test_can_jump.cpp)
  target_link_libraries(test_can_jump PRIVATE jump::robot_interface jump::fsm yaml-cpp GTest::gtest_main)
  target_compile_definitions(test_can_jump PRIVATE JUMP_EMULATOR_PATH="$<TARGET_FILE:jump_motor_emulator>")
  add_dependencies(test_can_jump jump_motor_emulator)
endif()

if(EXISTS ${PROJECT_SOURCE_DIR}/scripts/can/run_hil.sh)
  add_test(NAME can_hil_drivers
           COMMAND bash ${PROJECT_SOURCE_DIR}/scripts/can/run_hil.sh --build-dir ${PROJECT_BINARY_DIR} --suite drivers)
  set_tests_properties(can_hil_drivers PROPERTIES TIMEOUT 600 LABELS "can;hil")
  if(JUMP_CAN_JUMP_TEST)
    add_test(NAME can_hil_jump
             COMMAND bash ${PROJECT_SOURCE_DIR}/scripts/can/run_hil.sh --build-dir ${PROJECT_BINARY_DIR} --suite jump
                     --timeout 900)
    # Both boot a guest and share the kernel cache: not at the same time.
    set_tests_properties(can_hil_jump PROPERTIES TIMEOUT 1000 LABELS "can;hil" RESOURCE_LOCK can_hil)
    set_tests_properties(can_hil_drivers PROPERTIES RESOURCE_LOCK can_hil)
    # The planned back flip and window jump over CAN against the same jumps on the sim back end.
    add_test(NAME can_hil_flips
             COMMAND bash ${PROJECT_SOURCE_DIR}/scripts/can/run_hil.sh --build-dir ${PROJECT_BINARY_DIR} --suite flips
                     --timeout 900)
    set_tests_properties(can_hil_flips PROPERTIES TIMEOUT 1000 LABELS "can;hil" RESOURCE_LOCK can_hil)
  endif()
endif()
