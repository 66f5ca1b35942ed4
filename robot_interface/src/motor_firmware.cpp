#include "jump_can/motor_firmware.h"

#include <algorithm>
#include <cstring>

namespace jump {
namespace can {

MotorFirmware::MotorFirmware(uint32_t motor_id, const MotorRanges& ranges, double timeout_s)
    : id_(motor_id), ranges_(ranges), timeout_s_(timeout_s) {}

bool MotorFirmware::onFrame(const uint8_t* data, int length, double now, double raw_position) {
  if (length != kCommandLength) return false;
  CommandPayload payload;
  std::memcpy(payload.data(), data, kCommandLength);
  last_frame_time_ = now;
  if (const auto special = asSpecialFrame(payload)) {
    switch (*special) {
      case SpecialFrame::kEnterMotorMode:
        motor_mode_ = true;
        command_ = MotorCommand{};
        break;
      case SpecialFrame::kExitMotorMode:
        motor_mode_ = false;
        command_ = MotorCommand{};
        break;
      case SpecialFrame::kSetZero:
        zero_ = raw_position;
        break;
    }
    return true;
  }
  command_ = decodeCommand(payload, ranges_);
  return true;
}

double MotorFirmware::torque(double raw_position, double velocity, double now) const {
  if (!motor_mode_ || timedOut(now)) return 0.0;
  const double p = raw_position - zero_;
  const double tau = command_.kp * (command_.p_des - p) + command_.kd * (command_.v_des - velocity) + command_.t_ff;
  return std::clamp(tau, ranges_.torque.min, ranges_.torque.max);
}

MotorReply MotorFirmware::reply(double raw_position, double velocity, double now) const {
  MotorReply r;
  r.motor_id = static_cast<int>(id_);
  r.position = raw_position - zero_;
  r.velocity = velocity;
  r.torque = torque(raw_position, velocity, now);
  return r;
}

}  // namespace can
}  // namespace jump
