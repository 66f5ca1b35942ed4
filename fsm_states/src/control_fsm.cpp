#include "jump_fsm/control_fsm.h"

#include <cmath>

namespace jump::fsm {

ControlFSM::ControlFSM(ControlFSMData* data)
    : data_(data),
      passive_(data),
      standUp_(data),
      balanceStand_(data),
      jump_(data),
      damping_(data),
      currentState_(&passive_),
      nextState_(&passive_) {}

void ControlFSM::initialize() {
  currentState_ = &passive_;
  nextState_ = &passive_;
  operatingMode_ = OperatingMode::kNormal;
  data_->desiredMode = ControlMode::kPassive;
  currentState_->onEnter();
}

FSM_State* ControlFSM::stateFor(FsmStateName name) {
  switch (name) {
    case FsmStateName::kPassive: return &passive_;
    case FsmStateName::kStandUp: return &standUp_;
    case FsmStateName::kBalanceStand: return &balanceStand_;
    case FsmStateName::kJump: return &jump_;
    case FsmStateName::kDamping: return &damping_;
  }
  return &damping_;
}

bool ControlFSM::safetyPreCheck(const RobotSensors& s, bool sensors_ok, const char** why) const {
  if (!sensors_ok) return *why = "back end read failed", false;
  if (!s.motors_ok) return *why = "motors not ok", false;
  for (int i = 0; i < kNumJoints; ++i) {
    if (!std::isfinite(s.q[i]) || !std::isfinite(s.qd[i]) || !std::isfinite(s.tau_est[i]))
      return *why = "joint sensor not finite", false;
    if (std::abs(s.qd[i]) > data_->config->max_joint_speed_factor * data_->model->qd_max[i % kJointsPerLeg])
      return *why = "joint speed far above its limit", false;
  }
  if (!s.orientation.coeffs().allFinite() || !s.gyro_B.allFinite() || s.orientation.norm() < 0.5)
    return *why = "IMU not finite", false;
  if (currentState_->checkOrientation && !currentState_->checkSafeOrientation(why)) return false;
  return true;
}

void ControlFSM::switchTo(FSM_State* next) {
  if (currentState_ == &jump_) stop_latched_ = false;  // a latched stop belongs to the jump it was sent in
  currentState_->onExit();
  currentState_ = next;
  nextState_ = next;
  currentState_->onEnter();
}

void ControlFSM::estop(const char* why) {
  if (why != data_->report.fault.c_str()) data_->report.fault.assign(why);
  data_->desiredMode = ControlMode::kDamping;
  data_->jump.pending = false;
  operatingMode_ = OperatingMode::kEStop;
  if (currentState_ != &damping_) switchTo(&damping_);
}

namespace {
bool isStop(ControlMode m) { return m == ControlMode::kPassive || m == ControlMode::kDamping; }
const char* latchedStopFault(ControlMode m) {
  return m == ControlMode::kPassive ? "stop (passive) during the jump: held until the landing ended, then damping"
                                    : "stop (damping) during the jump: held until the landing ended";
}
}  // namespace

// A stop the operator asked for (requestControlMode: the desired mode passive or damping, no fault) while the
// jump state runs. Measured in MuJoCo (docs/controller.md, "Stops during a jump"): limp or damped in the push or
// the flight, a flip lands on its back or side; held, it lands on its feet. So: before the push (blend, or a
// jump refused at its start) it is damping at once; from the push on it is latched (the jump goes on) and
// becomes damping when the jump state hands over at the end of its landing. A fault is never latched: the
// pre-check and the jump state's own faults (which set the fault text first) go to damping at once.
void ControlFSM::latchStopDuringJump() {
  const ControlMode m = data_->desiredMode;
  if (!isStop(m) || !data_->report.fault.empty()) return;
  const JumpStage stage = jump_.stage();
  if (stage == JumpStage::kIdle || stage == JumpStage::kBlend) {
    data_->desiredMode = ControlMode::kDamping;  // never passive from the jump state
    return;
  }
  stop_latched_ = true;
  latched_stop_ = m;
  data_->desiredMode = ControlMode::kJump;
}

void ControlFSM::runFSM(const RobotSensors& sensors, bool sensors_ok, JointCommands* commands) {
  // Safety before the state runs. Damping itself is the safe state: nothing to escalate to.
  const char* why = "";
  if (currentState_ != &damping_ && !safetyPreCheck(sensors, sensors_ok, &why)) estop(why);
  if (currentState_ == &jump_) latchStopDuringJump();
  // A state (or the user) asked for Damping: that is an e-stop too.
  if (data_->desiredMode == ControlMode::kDamping && currentState_ != &damping_)
    estop(data_->report.fault.empty() ? "e-stop requested" : data_->report.fault.c_str());

  if (operatingMode_ != OperatingMode::kTransitioning) {
    const FsmStateName next = currentState_->checkTransition();
    if (next != currentState_->stateName && currentState_ == &jump_ &&
        (stop_latched_ || next == FsmStateName::kPassive)) {
      // The jump is over (landed and settled): the latched stop is carried out, as damping. PASSIVE is never
      // entered from the jump state (latchStopDuringJump leaves no passive request to it; this holds anyway).
      estop(stop_latched_ ? latchedStopFault(latched_stop_) : "passive asked for during the jump: damping");
    } else if (next != currentState_->stateName) {
      nextState_ = stateFor(next);
      if (operatingMode_ != OperatingMode::kEStop) operatingMode_ = OperatingMode::kTransitioning;
      else if (next == FsmStateName::kPassive) operatingMode_ = OperatingMode::kTransitioning;
    } else {
      currentState_->run();
    }
  }
  if (operatingMode_ == OperatingMode::kTransitioning) {
    const TransitionData t = currentState_->transition();
    if (t.done) {
      if (currentState_ == &damping_) data_->report.fault.clear();
      switchTo(nextState_);
      operatingMode_ = OperatingMode::kNormal;
    }
  }

  // Safety after: the leg controller clamps and refuses non-finite commands.
  if (currentState_ == &damping_) {
    data_->legController->writeDamping(commands);
    return;
  }
  if (!data_->legController->updateCommand(commands)) {
    estop("controller produced a non-finite command");
    data_->legController->writeDamping(commands);
  }
}

}  // namespace jump::fsm
