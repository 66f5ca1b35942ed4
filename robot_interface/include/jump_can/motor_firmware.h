#pragma once
// The motor controller's side of the MIT protocol, as its firmware behaves (Ben Katz's motor controller):
// special frames switch motor mode and set the zero; a command frame sets the impedance target; every frame
// gets a reply with position (relative to the zero), velocity and torque; after `timeout_s` (25 ms) without a
// frame the command is zeroed (kp = kd = t_ff = 0: the motor goes limp). All values in the motor frame.
#include <cstdint>

#include "jump_can/motor_codec.h"

namespace jump {
namespace can {

class MotorFirmware {
 public:
  MotorFirmware(uint32_t motor_id, const MotorRanges& ranges, double timeout_s = 0.025);

  // One received frame at time `now` (s) while the shaft is at `raw_position` (rad). Only 8-byte frames are
  // read (the firmware ignores others); returns true when the firmware answers.
  bool onFrame(const uint8_t* data, int length, double now, double raw_position);
  // Torque the firmware drives now (Nm): the impedance law in motor mode, clamped to the torque range; zero
  // outside motor mode or after the command timeout.
  double torque(double raw_position, double velocity, double now) const;
  MotorReply reply(double raw_position, double velocity, double now) const;

  bool motorMode() const { return motor_mode_; }
  bool timedOut(double now) const { return now - last_frame_time_ > timeout_s_; }
  const MotorCommand& command() const { return command_; }
  double zero() const { return zero_; }
  uint32_t id() const { return id_; }
  const MotorRanges& ranges() const { return ranges_; }

 private:
  uint32_t id_;
  MotorRanges ranges_;
  double timeout_s_;
  bool motor_mode_ = false;
  double zero_ = 0;  // raw position that reads 0
  MotorCommand command_;
  double last_frame_time_ = -1e9;
};

}  // namespace can
}  // namespace jump
