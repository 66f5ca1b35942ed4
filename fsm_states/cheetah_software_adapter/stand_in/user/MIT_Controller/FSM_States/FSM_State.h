// Stand-in for Cheetah-Software user/MIT_Controller/FSM_States/FSM_State.h: the control-mode numbers, the
// state names and the FSM_State<T> interface (onEnter, run, checkTransition, transition, onExit) with the
// members states use. K_OPTIMAL_JUMP and FSM_StateName::OPTIMAL_JUMP are the additions of docs/plugin.md.
#ifndef FSM_State_H
#define FSM_State_H
#include <string>

#include "ControlFSMData.h"
#include "TransitionData.h"

#define K_PASSIVE 0
#define K_STAND_UP 1
#define K_BALANCE_STAND 3
#define K_LOCOMOTION 4
#define K_LOCOMOTION_TEST 5
#define K_RECOVERY_STAND 6
#define K_VISION 8
#define K_BACKFLIP 9
#define K_FRONTJUMP 11
#define K_OPTIMAL_JUMP 12  // added for FSM_State_OptimalJump (docs/plugin.md)

#define K_JOINT_PD 51
#define K_IMPEDANCE_CONTROL 52

#define K_INVALID 100

enum class FSM_StateName {
  INVALID,
  PASSIVE,
  JOINT_PD,
  IMPEDANCE_CONTROL,
  STAND_UP,
  BALANCE_STAND,
  LOCOMOTION,
  RECOVERY_STAND,
  VISION,
  BACKFLIP,
  FRONTJUMP,
  OPTIMAL_JUMP,  // added for FSM_State_OptimalJump (docs/plugin.md)
};

template <typename T>
class FSM_State {
 public:
  EIGEN_MAKE_ALIGNED_OPERATOR_NEW
  FSM_State(ControlFSMData<T>* _controlFSMData, FSM_StateName stateNameIn, std::string stateStringIn)
      : _data(_controlFSMData), stateName(stateNameIn), nextStateName(stateNameIn), stateString(stateStringIn) {
    transitionData.zero();
  }

  virtual void onEnter() = 0;
  virtual void run() = 0;
  virtual FSM_StateName checkTransition() { return FSM_StateName::INVALID; }
  virtual TransitionData<T> transition() { return transitionData; }
  virtual void onExit() = 0;

  void turnOnAllSafetyChecks() { checkSafeOrientation = checkPDesFoot = checkForceFeedForward = checkLegSingularity = true; }
  void turnOffAllSafetyChecks() { checkSafeOrientation = checkPDesFoot = checkForceFeedForward = checkLegSingularity = false; }

  ControlFSMData<T>* _data;
  FSM_StateName stateName;
  FSM_StateName nextStateName;
  std::string stateString;
  T transitionDuration = 0;
  T tStartTransition = 0;
  TransitionData<T> transitionData;

  bool checkSafeOrientation = false;
  bool checkPDesFoot = false;
  bool checkForceFeedForward = false;
  bool checkLegSingularity = false;
};
#endif  // FSM_State_H
