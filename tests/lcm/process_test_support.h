#pragma once
// Shared set-up of the in-process controller-process tests (memq://, the test back end, the synthetic hops).
#include "jump_ctrl/process_config.h"
#include "jump_fsm/controller_config.h"
#include "jump/jump_task.h"
#include "jump/robot_model.h"

namespace jump::fsm::testing {

inline const RobotModel& robot() {
  static const RobotModel m = loadRobotModel(defaultRobotConfigPath());
  return m;
}

// The shipped controller config, playing uncertified entries (the synthetic hops are never certified).
inline ControllerConfig uncertifiedControllerConfig() {
  ControllerConfig c = loadControllerConfig(defaultControllerConfigPath());
  c.allow_uncertified = true;
  return c;
}

// The shipped process config, unpaced (step() runs as fast as the test calls it).
inline ProcessConfig unpacedProcessConfig() {
  ProcessConfig c = loadProcessConfig(defaultProcessConfigPath());
  c.realtime = false;
  return c;
}

inline JumpTask frontJump(double distance) {
  JumpTask t = defaultTask(JumpFamily::kFrontJump);
  t.distance = distance;
  return t;
}

}  // namespace jump::fsm::testing
