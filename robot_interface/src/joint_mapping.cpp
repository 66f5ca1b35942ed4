#include "jump_can/joint_mapping.h"

namespace jump {
namespace can {

MotorCommand toMotor(const JointMap& m, const JointCommand& j) {
  MotorCommand c;
  c.p_des = m.motorPosition(j.q_des);
  c.v_des = m.motorVelocity(j.qd_des);
  c.kp = m.motorStiffness(j.kp);
  c.kd = m.motorStiffness(j.kd);
  c.t_ff = m.motorTorque(j.tau_ff);
  return c;
}

JointCommand toJoint(const JointMap& m, const MotorCommand& c) {
  JointCommand j;
  j.q_des = m.jointPosition(c.p_des);
  j.qd_des = m.jointVelocity(c.v_des);
  j.kp = m.jointStiffness(c.kp);
  j.kd = m.jointStiffness(c.kd);
  j.tau_ff = m.jointTorque(c.t_ff);
  return j;
}

JointState toJoint(const JointMap& m, const MotorReply& r) {
  return JointState{m.jointPosition(r.position), m.jointVelocity(r.velocity), m.jointTorque(r.torque)};
}

}  // namespace can
}  // namespace jump
