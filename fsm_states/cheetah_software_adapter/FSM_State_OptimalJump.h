#ifndef FSM_STATE_OPTIMALJUMP_H
#define FSM_STATE_OPTIMALJUMP_H
// FSM_State_OptimalJump: the quadruped_jump controller's jump state (jump::fsm::FSM_State_Jump: a planned
// library trajectory, flight, touchdown detection, landing, settle) as a Cheetah-Software FSM state.
//
// Drop-in for user/MIT_Controller/FSM_States/ of a Cheetah-Software tree (docs/plugin.md): this header, its
// .cpp, FSM_StateName::OPTIMAL_JUMP, K_OPTIMAL_JUMP, four user parameters, and a link to
// jump::cheetah_adapter (find_package(quadruped_jump)).
//
// Cycle: BALANCE_STAND --(control_mode = K_OPTIMAL_JUMP)--> OPTIMAL_JUMP. onEnter() reads the task from the
// user parameters (jump_family, jump_distance, jump_rotation, jump_landing_height) and starts the jump, or
// refuses it (not standing, no library entry, out of range). When the robot has landed and stands again (or
// the start was refused) checkTransition() sets control_mode = K_BALANCE_STAND and returns BALANCE_STAND, so
// the stand does not re-enter the jump. A failed safety check (attitude off the plan, joint speed, NaN) makes
// the state write damping commands until control_mode asks for PASSIVE or RECOVERY_STAND. While the jump
// runs only PASSIVE is obeyed (an e-stop); other modes wait for the landing.
//
// Time: the state's clock advances controlParameters->controller_dt per call (Cheetah's 500 Hz: 0.002 s).
#include <string>

#include "FSM_State.h"
#include "jump_cheetah/optimal_jump_core.h"

template <typename T>
class FSM_State_OptimalJump : public FSM_State<T> {
 public:
  // Configuration from the installed package (jump::configDir(); $JUMP_CONFIG_DIR overrides it), the library
  // from $JUMP_LIBRARY_DIR.
  explicit FSM_State_OptimalJump(ControlFSMData<T>* _controlFSMData);
  // Explicit options (files or in-process objects); options.dt = 0 takes controller_dt.
  FSM_State_OptimalJump(ControlFSMData<T>* _controlFSMData, jump::cheetah::OptimalJumpCore::Options options);

  void onEnter();
  void run();
  FSM_StateName checkTransition();
  TransitionData<T> transition();
  void onExit();

  const jump::cheetah::OptimalJumpCore& core() const { return core_; }

 private:
  static jump::cheetah::OptimalJumpCore::Options withDt(jump::cheetah::OptimalJumpCore::Options o, double dt);
  void readSensors();
  void writeCommands();

  jump::cheetah::OptimalJumpCore core_;
  jump::cheetah::AdapterSensors sensors_;
  jump::cheetah::AdapterCommand command_;
  double time_ = 0;  // s, the state's clock
};

#endif  // FSM_STATE_OPTIMALJUMP_H
