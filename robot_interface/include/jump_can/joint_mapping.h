#pragma once
// Joint <-> motor conversion for one joint (docs/can-wiring.md "Mapping"). The motor controller reports its
// output shaft (after its 6:1 planetary); the knee has a further belt reduction `ratio` (9.33/6 = 1.555),
// ab/ad and hip have ratio 1. `sign` is +-1 (mirrored motors on the left and right legs), `offset` the joint
// angle at which the motor reads zero (the calibration pose its zero was set in):
//   q_joint  = sign * p_motor / ratio + offset      p_motor = sign * ratio * (q_joint - offset)
//   qd_joint = sign * v_motor / ratio               tau_joint = sign * ratio * tau_motor
//   kp_motor = kp_joint / ratio^2                   kd_motor = kd_joint / ratio^2
#include "jump_can/motor_codec.h"

namespace jump {
namespace can {

struct JointMap {
  double sign = 1.0;
  double offset = 0.0;  // rad, joint frame
  double ratio = 1.0;   // motor output turns per joint turn

  double motorPosition(double q_joint) const { return sign * ratio * (q_joint - offset); }
  double jointPosition(double p_motor) const { return sign * p_motor / ratio + offset; }
  double motorVelocity(double qd_joint) const { return sign * ratio * qd_joint; }
  double jointVelocity(double v_motor) const { return sign * v_motor / ratio; }
  double motorTorque(double tau_joint) const { return sign * tau_joint / ratio; }
  double jointTorque(double tau_motor) const { return sign * ratio * tau_motor; }
  double motorStiffness(double kp_joint) const { return kp_joint / (ratio * ratio); }
  double jointStiffness(double kp_motor) const { return kp_motor * ratio * ratio; }
};

// One joint's impedance command and state in the joint frame.
struct JointCommand {
  double q_des = 0, qd_des = 0, kp = 0, kd = 0, tau_ff = 0;
};
struct JointState {
  double q = 0, qd = 0, tau = 0;
};

MotorCommand toMotor(const JointMap& map, const JointCommand& joint);
JointCommand toJoint(const JointMap& map, const MotorCommand& motor);
JointState toJoint(const JointMap& map, const MotorReply& reply);

}  // namespace can
}  // namespace jump
