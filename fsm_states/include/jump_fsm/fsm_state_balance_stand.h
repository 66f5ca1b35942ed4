#pragma once
// BalanceStand: standing balance by joint PD to the stand with a small correction: the feet targets (body
// frame) are rotated toward the measured roll/pitch so the legs push the trunk level, and shifted by the CoM
// height error when the back end measures the height; gravity feed-forward J^T f holds the weight.
// Also runs the standing check that gates a jump.
#include "jump_fsm/fsm_state.h"

namespace jump::fsm {

class FSM_State_BalanceStand : public FSM_State {
 public:
  explicit FSM_State_BalanceStand(ControlFSMData* data);
  void onEnter() override;
  void run() override;
  FsmStateName checkTransition() override;
};

// Writes the stand command into the leg controller: joint PD with `gains` to `q_target`, gravity
// feed-forward scaled by `weight_share` (0..1), qd_des 0.
void commandStandPosture(ControlFSMData* data, const JointVector& q_target, const PdGains& gains, double weight_share);
// Joint torques (per joint) that hold the body weight shared over four feet at the measured posture.
void gravityFeedForward(const ControlFSMData& data, JointVector* tau);
// The standing check: joints near the stand, slow, trunk level (no allocation).
bool isStanding(const ControlFSMData& data);

}  // namespace jump::fsm
