#pragma once
// Shared fixtures for the controller tests: robot, config, synthetic library, a stand-up helper.
#include <memory>

#include "jump/robot_model.h"
#include "jump_fsm/jump_controller.h"
#include "jump_fsm/synthetic_jump.h"
#include "jump_fsm/test_bridge.h"

namespace jump::fsm::testing {

const RobotModel& robot();
ControllerConfig defaultConfig();  // shipped config, selector tolerance 0.05 (nearest entry), uncertified allowed
const TrajectoryLibrary& syntheticLibrary();  // front jumps 0.1, 0.2, 0.3 m

// Runs `seconds` of control.
void runFor(TestRobotBridge& bridge, JumpController& ctrl, double seconds);
// Passive -> StandUp -> BalanceStand and waits until the standing check has held long enough for a jump.
// Returns false when it never got there within 4 s.
bool standUp(TestRobotBridge& bridge, JumpController& ctrl);
JumpTask frontJump(double distance);

}  // namespace jump::fsm::testing
