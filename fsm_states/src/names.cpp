#include "jump_fsm/jump_controller_enums.h"

namespace jump::fsm {

const char* controlModeName(ControlMode m) {
  switch (m) {
    case ControlMode::kPassive: return "passive";
    case ControlMode::kStandUp: return "stand_up";
    case ControlMode::kBalanceStand: return "balance_stand";
    case ControlMode::kJump: return "jump";
    case ControlMode::kDamping: return "damping";
  }
  return "unknown";
}

bool controlModeFromInt(int value, ControlMode* mode) {
  switch (value) {
    case 0: *mode = ControlMode::kPassive; return true;
    case 1: *mode = ControlMode::kStandUp; return true;
    case 3: *mode = ControlMode::kBalanceStand; return true;
    case 9: *mode = ControlMode::kJump; return true;
    case 99: *mode = ControlMode::kDamping; return true;
    default: return false;
  }
}

const char* fsmStateName(FsmStateName s) {
  switch (s) {
    case FsmStateName::kPassive: return "PASSIVE";
    case FsmStateName::kStandUp: return "STAND_UP";
    case FsmStateName::kBalanceStand: return "BALANCE_STAND";
    case FsmStateName::kJump: return "JUMP";
    case FsmStateName::kDamping: return "DAMPING";
  }
  return "UNKNOWN";
}

const char* operatingModeName(OperatingMode m) {
  switch (m) {
    case OperatingMode::kNormal: return "NORMAL";
    case OperatingMode::kTransitioning: return "TRANSITIONING";
    case OperatingMode::kEStop: return "ESTOP";
  }
  return "UNKNOWN";
}

const char* jumpStageName(JumpStage s) {
  switch (s) {
    case JumpStage::kIdle: return "idle";
    case JumpStage::kBlend: return "blend";
    case JumpStage::kStance: return "stance";
    case JumpStage::kFlight: return "flight";
    case JumpStage::kUntuck: return "untuck";
    case JumpStage::kLanding: return "landing";
    case JumpStage::kSettle: return "settle";
  }
  return "unknown";
}

}  // namespace jump::fsm
