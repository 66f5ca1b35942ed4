#pragma once
// Damping (e-stop): kp = 0, joint damping only, no feed-forward. Entered on every fault; left only to
// Passive, on request.
#include "jump_fsm/fsm_state.h"

namespace jump::fsm {

class FSM_State_Damping : public FSM_State {
 public:
  explicit FSM_State_Damping(ControlFSMData* data);
  void onEnter() override;
  void run() override;
  FsmStateName checkTransition() override;
};

}  // namespace jump::fsm
