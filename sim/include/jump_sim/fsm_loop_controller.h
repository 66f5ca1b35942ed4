#pragma once
// The project's controller (jump::fsm::JumpController, fsm_states/) behind the runner's LoopController seam.
// Library jump_sim_fsm (sim + fsm_states); it defines JUMP_SIM_HAVE_FSM for its users.
#include <functional>
#include <memory>
#include <string>

#include "jump/robot_model.h"
#include "jump/trajectory_library.h"
#include "jump_fsm/controller_config.h"
#include "jump_sim/loop_controller.h"

namespace jump::sim {

// `library` must outlive the controller. `controller_config_path` empty = the shipped default.
// `allow_uncertified` forces the controller to accept uncertified entries (certification runs); `edit`
// (may be empty) changes the loaded configuration (studies, tests).
using ControllerConfigEdit = std::function<void(fsm::ControllerConfig*)>;
std::unique_ptr<LoopController> makeFsmController(const RobotModel& robot, const std::string& controller_config_path,
                                                  const TrajectoryLibrary* library, bool allow_uncertified = false,
                                                  const ControllerConfigEdit& edit = {});
// The controller with a private one-entry library holding `trajectory` for `task`: it plays exactly this
// plan (sim_jump --trajectory, certification of one entry).
std::unique_ptr<LoopController> makeFsmControllerForTrajectory(const RobotModel& robot,
                                                               const std::string& controller_config_path,
                                                               const JumpTask& task, const Trajectory& trajectory,
                                                               const ControllerConfigEdit& edit = {});
// The entry the controller of `controller_config_path` plays for `task` from `library` (its selector accuracy,
// certificate and min_success_rate gates, plausibility): empty on success, else why it refuses.
std::string selectAsTheController(const RobotModel& robot, const std::string& controller_config_path,
                                  const TrajectoryLibrary& library, const JumpTask& task, bool allow_uncertified,
                                  Selection* selection);
// A one-entry library for a single trajectory file played for `task` (sim_jump --trajectory).
TrajectoryLibrary singleEntryLibrary(const JumpTask& task, const Trajectory& trajectory, const RobotModel& robot,
                                     const std::string& id = "trajectory");

}  // namespace jump::sim
