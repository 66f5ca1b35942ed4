#pragma once
// The checks every jump request goes through before the jump state may start it, shared by
// JumpController::requestJump and the Cheetah-Software adapter (fsm_states/cheetah_software_adapter/).
#include <string>

#include "jump/jump_task.h"
#include "jump/trajectory_library.h"
#include "jump_fsm/controller_config.h"

namespace jump::fsm {

// The task against the controller's limits: known family, finite values, distance, rotation and landing
// height inside the configured ranges, validateTask(). "" when it passes, else why not.
std::string checkJumpTask(const ControllerConfig& config, const JumpTask& task);

// The library entry for `task` (selector options and certification policy from the config), its trajectory
// plausible for `model` (a library built in memory or loaded without a model never met that check). "" and
// *selection filled when one fits, else why not (*selection then undefined).
std::string selectJumpEntry(const ControllerConfig& config, const RobotModel& model, const TrajectoryLibrary* library,
                            const JumpTask& task, Selection* selection);

}  // namespace jump::fsm
