#include "jump_fsm/fsm_state_balance_stand.h"

#include <algorithm>
#include <cmath>

namespace jump::fsm {

void gravityFeedForward(const ControlFSMData& data, JointVector* tau) {
  const LegController& L = *data.legController;
  const StateEstimate& e = data.stateEstimator->estimate();
  // Each foot pushes the ground with a quarter of the weight, world -z, expressed in B.
  const Vec3 f_on_ground_B = e.rBody * Vec3(0, 0, -data.model->mass * data.model->gravity / kNumLegs);
  for (int leg = 0; leg < kNumLegs; ++leg) {
    const Vec3 t = L.torqueForFootForce(leg, f_on_ground_B);
    for (int j = 0; j < kJointsPerLeg; ++j) (*tau)[jointIndex(leg, j)] = t[j];
  }
}

void commandStandPosture(ControlFSMData* data, const JointVector& q_target, const PdGains& gains, double weight_share) {
  JointVector tau{};
  gravityFeedForward(*data, &tau);
  LegController& L = *data->legController;
  for (int leg = 0; leg < kNumLegs; ++leg) {
    LegControllerCommand& c = L.commands[leg];
    c.zero();
    for (int j = 0; j < kJointsPerLeg; ++j) {
      c.qDes[j] = q_target[jointIndex(leg, j)];
      c.tauFeedForward[j] = weight_share * tau[jointIndex(leg, j)];
    }
    c.kpJoint = gains.kp.asDiagonal();
    c.kdJoint = gains.kd.asDiagonal();
  }
}

bool isStanding(const ControlFSMData& data) {
  const ControllerConfig& c = *data.config;
  const LegController& L = *data.legController;
  for (int leg = 0; leg < kNumLegs; ++leg) {
    const Vec3 qs = L.standQ(leg);
    for (int j = 0; j < kJointsPerLeg; ++j) {
      if (!(std::abs(L.datas[leg].q[j] - qs[j]) <= c.standing_max_joint_error)) return false;
      if (!(std::abs(L.qdFiltered[leg][j]) <= c.standing_max_joint_speed)) return false;
    }
  }
  const Mat3 R = data.stateEstimator->estimate().orientation.toRotationMatrix();
  return std::acos(std::max(-1.0, std::min(1.0, R(2, 2)))) <= c.standing_max_tilt;
}

FSM_State_BalanceStand::FSM_State_BalanceStand(ControlFSMData* data)
    : FSM_State(data, FsmStateName::kBalanceStand, "BALANCE_STAND") {}

void FSM_State_BalanceStand::onEnter() {
  markEntered();
  data_->report.standing_since = -1;
}

void FSM_State_BalanceStand::run() {
  const ControllerConfig& c = config();
  const StateEstimate& e = estimate();
  const LegKinematics& kin = legs().kinematics();
  const RobotModel& model = *data_->model;
  // Roll/pitch of the trunk (yaw is free while standing).
  const Vec3 rpy = rpyFromRotation(e.orientation.toRotationMatrix());
  const Mat3 R_tilt = rotationFromRpy(Vec3(rpy.x(), rpy.y(), 0.0));
  double dz = 0;  // m, CoM height error (+: too low)
  if (data_->stateEstimator->hasBodyPosition())
    dz = std::max(-0.05, std::min(0.05, model.standHeight() - e.position.z()));
  JointVector q_target{};
  for (int leg = 0; leg < kNumLegs; ++leg) {
    const Vec3 q_stand = legs().standQ(leg);
    const Vec3 p_stand = kin.footInBody(leg, q_stand);
    // Feet where a level trunk would have them (R p): tracking these rotates the trunk back to level.
    Vec3 p = p_stand + c.stand_attitude_gain * (R_tilt * p_stand - p_stand);
    p.z() -= c.stand_height_gain * dz;
    Vec3 q = q_stand;
    if (!kin.inverse(leg, p, &q)) q = q_stand;
    for (int j = 0; j < kJointsPerLeg; ++j) q_target[jointIndex(leg, j)] = q[j];
  }
  commandStandPosture(data_, q_target, c.stand_gains, 1.0);
  const bool standing = isStanding(*data_);
  data_->report.standing = standing;
  if (!standing) data_->report.standing_since = -1;
  else if (data_->report.standing_since < 0) data_->report.standing_since = data_->time;
}

FsmStateName FSM_State_BalanceStand::checkTransition() {
  if (data_->desiredMode == ControlMode::kJump && !data_->jump.pending) data_->desiredMode = ControlMode::kBalanceStand;
  return stateForDesiredMode();
}

}  // namespace jump::fsm
