#include "jump_fsm/fsm_state.h"

#include <cmath>

namespace jump::fsm {

FsmStateName stateOfMode(ControlMode mode) {
  switch (mode) {
    case ControlMode::kPassive: return FsmStateName::kPassive;
    case ControlMode::kStandUp: return FsmStateName::kStandUp;
    case ControlMode::kBalanceStand: return FsmStateName::kBalanceStand;
    case ControlMode::kJump: return FsmStateName::kJump;
    case ControlMode::kDamping: return FsmStateName::kDamping;
  }
  return FsmStateName::kDamping;
}

// The whole transition table. Passive and Damping (e-stop) are reachable from everywhere; Damping is left
// only to Passive; BalanceStand needs a StandUp first; a jump is entered only from BalanceStand through a
// jump command and, once started, can only be aborted (Passive, Damping).
bool transitionAllowed(FsmStateName from, ControlMode mode, const char** why) {
  const char* reason = "";
  bool ok = false;
  if (mode == ControlMode::kDamping || mode == ControlMode::kPassive) {
    ok = true;
  } else {
    switch (from) {
      case FsmStateName::kPassive:
        ok = mode == ControlMode::kStandUp;
        reason = mode == ControlMode::kBalanceStand ? "stand up first (passive -> stand_up -> balance_stand)"
                                                    : "from passive only stand_up is allowed";
        break;
      case FsmStateName::kStandUp:
        ok = mode == ControlMode::kStandUp;
        reason = "stand-up in progress; balance_stand follows by itself";
        break;
      case FsmStateName::kBalanceStand:
        ok = mode == ControlMode::kBalanceStand || mode == ControlMode::kStandUp || mode == ControlMode::kJump;
        reason = "not allowed from balance_stand";
        break;
      case FsmStateName::kJump:
        ok = false;
        reason = "jump in progress: only passive or damping may interrupt it";
        break;
      case FsmStateName::kDamping:
        ok = false;
        reason = "in damping (e-stop): request passive first";
        break;
    }
  }
  if (!ok && why) *why = reason;
  return ok;
}

FsmStateName FSM_State::stateForDesiredMode() const {
  const FsmStateName target = stateOfMode(data_->desiredMode);
  if (target == stateName) return stateName;
  const char* why = nullptr;
  return transitionAllowed(stateName, data_->desiredMode, &why) ? target : stateName;
}

bool FSM_State::checkSafeOrientation(const char** why) const {
  // Tilt = angle between the body's z axis and the world vertical (wrap-free, yaw ignored).
  const Mat3 R = estimate().orientation.toRotationMatrix();
  const double tilt = std::acos(std::max(-1.0, std::min(1.0, R(2, 2))));
  if (tilt > config().max_tilt_outside_rotation) {
    *why = "attitude outside the safe range (no rotation planned)";
    return false;
  }
  return true;
}

}  // namespace jump::fsm
