#include "jump_fsm/fsm_state_damping.h"

namespace jump::fsm {

FSM_State_Damping::FSM_State_Damping(ControlFSMData* data) : FSM_State(data, FsmStateName::kDamping, "DAMPING") {
  checkOrientation = false;
}

void FSM_State_Damping::onEnter() { markEntered(); }

void FSM_State_Damping::run() {
  // kp 0, kd = damping_kd toward zero speed, no feed-forward.
  LegController& L = legs();
  for (int leg = 0; leg < kNumLegs; ++leg) {
    LegControllerCommand& c = L.commands[leg];
    c.zero();
    c.qDes = L.datas[leg].q;
    c.kdJoint = Mat3::Identity() * config().damping_kd;
  }
}

FsmStateName FSM_State_Damping::checkTransition() {
  return data_->desiredMode == ControlMode::kPassive ? FsmStateName::kPassive : FsmStateName::kDamping;
}

}  // namespace jump::fsm
