#pragma once
// Passive: no torque on any joint (Cheetah-Software FSM_State_Passive). The start state.
#include "jump_fsm/fsm_state.h"

namespace jump::fsm {

class FSM_State_Passive : public FSM_State {
 public:
  explicit FSM_State_Passive(ControlFSMData* data);
  void onEnter() override;
  void run() override;
  FsmStateName checkTransition() override;
};

}  // namespace jump::fsm
