# FSM_State_OptimalJump (fsm_states/cheetah_software_adapter/) compiled against our stand-in of the
# Cheetah-Software declarations and driven as Cheetah-Software's ControlFSM drives its states, on the test
# robot (jump::fsm::TestRobotBridge).
add_executable(test_cheetah_adapter test_cheetah_adapter.cpp)
target_link_libraries(test_cheetah_adapter PRIVATE jump_cheetah_fsm_state_stand_in jump::fsm GTest::gtest_main)
gtest_discover_tests(test_cheetah_adapter DISCOVERY_TIMEOUT 60 PROPERTIES LABELS "cheetah_adapter")
