#include "jump_fsm/fsm_state_stand_up.h"

#include "jump/interpolation.h"
#include "jump_fsm/fsm_state_balance_stand.h"

namespace jump::fsm {

FSM_State_StandUp::FSM_State_StandUp(ControlFSMData* data) : FSM_State(data, FsmStateName::kStandUp, "STAND_UP") {}

void FSM_State_StandUp::onEnter() {
  markEntered();
  for (int leg = 0; leg < kNumLegs; ++leg)
    for (int j = 0; j < kJointsPerLeg; ++j) q_start_[jointIndex(leg, j)] = legs().datas[leg].q[j];
}

void FSM_State_StandUp::run() {
  const double T = config().stand_up_duration;
  const double x = timeInState() / T;
  const double s = smootherstep(x);
  const double ds = smootherstepDerivative(x) / T;  // 1/s
  JointVector tau{};
  gravityFeedForward(*data_, &tau);
  LegController& L = legs();
  const PdGains& g = config().stand_up_gains;
  for (int leg = 0; leg < kNumLegs; ++leg) {
    LegControllerCommand& c = L.commands[leg];
    c.zero();
    const Vec3 q_stand = L.standQ(leg);
    for (int j = 0; j < kJointsPerLeg; ++j) {
      const double q0 = q_start_[jointIndex(leg, j)];
      c.qDes[j] = lerp(q0, q_stand[j], s);
      c.qdDes[j] = (q_stand[j] - q0) * ds;
      c.tauFeedForward[j] = s * tau[jointIndex(leg, j)];
    }
    c.kpJoint = g.kp.asDiagonal();
    c.kdJoint = g.kd.asDiagonal();
  }
}

FsmStateName FSM_State_StandUp::checkTransition() {
  if (data_->desiredMode == ControlMode::kPassive || data_->desiredMode == ControlMode::kDamping)
    return stateForDesiredMode();
  if (timeInState() >= config().stand_up_duration) {
    data_->desiredMode = ControlMode::kBalanceStand;
    return FsmStateName::kBalanceStand;
  }
  return stateName;
}

}  // namespace jump::fsm
