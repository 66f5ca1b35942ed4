#pragma once
// Cheetah-Software's ControlFSM: one instance of every state, operating modes NORMAL / TRANSITIONING /
// ESTOP, and the safety checks wrapped around each state's run(): before it, back-end health, NaN sensors,
// joint speeds and the state's attitude check; after it, the leg controller's clamps and NaN guard. Any
// failure sends the FSM to Damping (e-stop) with the reason in the report.
//
// Stops during a jump (docs/controller.md, "Stops during a jump"): a stop the operator asks for (passive or
// damping) while the jump state moves the robot (push, flight, landing) is latched until the landing ends and
// then goes to Damping; before the push (blend) it goes to Damping at once. A fault goes to Damping at once
// in every stage. PASSIVE is never entered from the jump state.
#include "jump_fsm/fsm_state_balance_stand.h"
#include "jump_fsm/fsm_state_damping.h"
#include "jump_fsm/fsm_state_jump.h"
#include "jump_fsm/fsm_state_passive.h"
#include "jump_fsm/fsm_state_stand_up.h"

namespace jump::fsm {

class ControlFSM {
 public:
  explicit ControlFSM(ControlFSMData* data);
  void initialize();  // Passive, NORMAL
  // One tick: pre-checks, state run or transition, post-checks; writes `commands`.
  void runFSM(const RobotSensors& sensors, bool sensors_ok, JointCommands* commands);
  // E-stop now: Damping with `why` as the fault.
  void estop(const char* why);

  FsmStateName currentStateName() const { return currentState_->stateName; }
  OperatingMode operatingMode() const { return operatingMode_; }
  const FSM_State_Jump& jumpState() const { return jump_; }
  // The stop latched during the current jump (passive or damping as asked for), or nullptr: none.
  const ControlMode* latchedStop() const { return stop_latched_ ? &latched_stop_ : nullptr; }

 private:
  FSM_State* stateFor(FsmStateName name);
  bool safetyPreCheck(const RobotSensors& sensors, bool sensors_ok, const char** why) const;
  void switchTo(FSM_State* next);
  void latchStopDuringJump();

  ControlFSMData* data_;
  FSM_State_Passive passive_;
  FSM_State_StandUp standUp_;
  FSM_State_BalanceStand balanceStand_;
  FSM_State_Jump jump_;
  FSM_State_Damping damping_;
  FSM_State* currentState_;
  FSM_State* nextState_;
  OperatingMode operatingMode_ = OperatingMode::kNormal;
  bool stop_latched_ = false;
  ControlMode latched_stop_ = ControlMode::kDamping;
};

}  // namespace jump::fsm
