#include "fsm_test_support.h"

#include <cmath>

namespace jump::fsm::testing {

const RobotModel& robot() {
  static const RobotModel m = loadRobotModel(defaultRobotConfigPath());
  return m;
}

ControllerConfig defaultConfig() {
  ControllerConfig c = loadControllerConfig(defaultControllerConfigPath());
  // The synthetic library has 0.1 m steps; with the shipped tolerance the selector would (rightly) prefer the
  // cheapest entry within 0.1 m. Tests want the nearest one.
  c.selector_tolerance = 0.05;
  // The synthetic entries are fixtures, never certified by the simulator; the shipped config refuses such
  // entries (tested in test_jump_commands), the other tests play them.
  c.allow_uncertified = true;
  return c;
}

const TrajectoryLibrary& syntheticLibrary() {
  static const TrajectoryLibrary lib = makeSyntheticLibrary(robot());
  return lib;
}

void runFor(TestRobotBridge& bridge, JumpController& ctrl, double seconds) {
  runControlLoop(bridge, ctrl, ctrl.dt(), static_cast<long>(std::lround(seconds / ctrl.dt())));
}

bool standUp(TestRobotBridge& bridge, JumpController& ctrl) {
  std::string why;
  if (!ctrl.requestControlMode(ControlMode::kStandUp, &why)) return false;
  const double dt = ctrl.dt();
  const ControllerConfig& c = ctrl.config();
  for (double t = 0; t < 4.0; t += dt) {
    runControlLoop(bridge, ctrl, dt, 1);
    const JumpStatus s = ctrl.status();
    if (s.state == FsmStateName::kBalanceStand && s.standing && t > c.stand_up_duration + c.standing_min_time + 0.1)
      return true;
  }
  return false;
}

JumpTask frontJump(double distance) {
  JumpTask t = defaultTask(JumpFamily::kFrontJump);
  t.distance = distance;
  return t;
}

}  // namespace jump::fsm::testing
