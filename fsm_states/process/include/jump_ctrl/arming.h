#pragma once
// Arming (docs/security.md): a jump command is accepted only while armed. An arm lasts at most
// kMaxArmDuration s of robot time and ends early when a jump completes, on a stop or a fault (the FSM in
// PASSIVE or DAMPING, or the operating mode ESTOP), or on an explicit disarm.
#include <cstdint>
#include <string>

#include "jump_fsm/jump_controller.h"

namespace jump::fsm {

constexpr double kMaxArmDuration = 30.0;  // s

class Arming {
 public:
  // Arms until now + duration. Refused (false, *why) for a duration outside (0, kMaxArmDuration] or while the
  // robot is not in STAND_UP / BALANCE_STAND (an arm there would end at the next tick, or during a jump, at
  // its landing). A second arm replaces the first.
  bool arm(double duration, const JumpStatus& s, std::string* why);
  void disarm(const std::string& reason);
  // Once per tick, after the controller ran: expiry, a completed jump, a stop or a fault end the arm.
  void update(const JumpStatus& s);
  bool armed() const { return armed_; }
  double remaining(double now) const;  // s, 0 when disarmed
  const std::string& disarmReason() const { return disarm_reason_; }

 private:
  bool armed_ = false;
  double until_ = 0;                // s of robot time
  uint32_t jumps_at_arm_ = 0;
  std::string disarm_reason_;
};

}  // namespace jump::fsm
