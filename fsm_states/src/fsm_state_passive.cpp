#include "jump_fsm/fsm_state_passive.h"

namespace jump::fsm {

FSM_State_Passive::FSM_State_Passive(ControlFSMData* data) : FSM_State(data, FsmStateName::kPassive, "PASSIVE") {
  checkOrientation = false;
}

void FSM_State_Passive::onEnter() { markEntered(); }

void FSM_State_Passive::run() { legs().zeroCommand(); }

FsmStateName FSM_State_Passive::checkTransition() { return stateForDesiredMode(); }

}  // namespace jump::fsm
