#pragma once
// Cheetah-Software's LegController: per leg a command (what the active state wants) and data (measured
// state with foot position, velocity and Jacobian in the hip frame). updateCommand() turns the commands
// into the joint-level commands a back end applies, with the safety clamps: joint targets inside the
// joint limits, feed-forward torque inside +-tau_max, gains inside [0, max], and a NaN guard.
#include <array>

#include "jump/leg_kinematics.h"
#include "jump/leg_types.h"
#include "jump/robot_bridge.h"
#include "jump_fsm/controller_config.h"

namespace jump::fsm {

class LegController {
 public:
  LegController(const RobotModel& model, const ControllerConfig& config);

  // Fills datas from the sensors (q, qd, tau_est; p, v, J from the kinematics).
  void updateData(const RobotSensors& sensors);
  void zeroCommand();
  // Writes the joint commands: q_des, qd_des and the joint PD gains pass through (clamped); tau_ff =
  // tauFeedForward + J^T (forceFeedForward + kpCartesian (pDes - p) + kdCartesian (vDes - v)), clamped.
  // Returns false (and writes a damping command) when any commanded value is not finite.
  bool updateCommand(JointCommands* out) const;
  // Damping command: kp 0, kd = damping_kd, q_des = measured q, tau_ff 0.
  void writeDamping(JointCommands* out) const;

  // Per-leg helpers.
  Vec3 standQ(int leg) const { return model_.standJointAngles(leg); }
  // Joint torques that hold `force_on_ground_B` (force the foot exerts on the ground, body frame): J^T f.
  Vec3 torqueForFootForce(int leg, const Vec3& force_on_ground_B) const;
  const LegKinematics& kinematics() const { return kin_; }
  const RobotModel& model() const { return model_; }

  std::array<LegControllerCommand, kNumLegs> commands;
  std::array<LegControllerData, kNumLegs> datas;
  // rad/s, each leg's qd through a first-order low-pass (joint_speed_filter_time_constant): for "is it still"
  // checks, not for control. Not finite until the first updateData().
  std::array<Vec3, kNumLegs> qdFiltered;

 private:
  const RobotModel& model_;
  const ControllerConfig& config_;
  LegKinematics kin_;
};

// Eq. 15 at one joint: tau = tau_ff + kp (q_des - q) + kd (qd_des - qd).
inline double jointPdTorque(double tau_ff, double kp, double kd, double q_des, double q, double qd_des, double qd) {
  return tau_ff + kp * (q_des - q) + kd * (qd_des - qd);
}

}  // namespace jump::fsm
