#include "jump_ctrl/arming.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace jump::fsm {

bool Arming::arm(double duration, const JumpStatus& s, std::string* why) {
  if (!std::isfinite(duration) || duration <= 0 || duration > kMaxArmDuration) {
    char b[96];
    std::snprintf(b, sizeof b, "arm duration %g s outside (0, %g] s", duration, kMaxArmDuration);
    *why = b;
    return false;
  }
  if (s.state != FsmStateName::kStandUp && s.state != FsmStateName::kBalanceStand) {
    *why = std::string("arm refused in ") + fsmStateName(s.state) + " (stand up first; not during a jump)";
    return false;
  }
  armed_ = true;
  until_ = s.time + duration;
  jumps_at_arm_ = s.jumps_completed;
  why->clear();
  return true;
}

void Arming::disarm(const std::string& reason) {
  if (!armed_) return;
  armed_ = false;
  disarm_reason_ = reason;
}

void Arming::update(const JumpStatus& s) {
  if (!armed_) return;
  // The jump state itself is left alone: a jump in flight ends the arm when it lands (jumps_completed) or
  // when it faults (DAMPING).
  if (s.jumps_completed != jumps_at_arm_) disarm("jump completed");
  else if (s.state == FsmStateName::kDamping || s.operating_mode == OperatingMode::kEStop) disarm("fault or e-stop");
  else if (s.state == FsmStateName::kPassive) disarm("stopped (passive)");
  else if (s.time >= until_) disarm("arm expired");
}

double Arming::remaining(double now) const { return armed_ ? std::max(0.0, until_ - now) : 0.0; }

}  // namespace jump::fsm
