#pragma once
// StandUp: joint targets ramp (quintic, stand_up_duration seconds) from wherever the legs are to the stand,
// the gravity feed-forward ramps in with them; hands over to BalanceStand when done.
#include "jump_fsm/fsm_state.h"

namespace jump::fsm {

class FSM_State_StandUp : public FSM_State {
 public:
  explicit FSM_State_StandUp(ControlFSMData* data);
  void onEnter() override;
  void run() override;
  FsmStateName checkTransition() override;

 private:
  JointVector q_start_{};
};

}  // namespace jump::fsm
