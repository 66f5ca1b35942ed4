// FSM_State_OptimalJump (see the header and docs/plugin.md).
#include "FSM_State_OptimalJump.h"

#include <iostream>

template <typename T>
jump::cheetah::OptimalJumpCore::Options FSM_State_OptimalJump<T>::withDt(jump::cheetah::OptimalJumpCore::Options o,
                                                                         double dt) {
  if (o.dt <= 0) o.dt = dt;
  return o;
}

template <typename T>
FSM_State_OptimalJump<T>::FSM_State_OptimalJump(ControlFSMData<T>* _controlFSMData)
    : FSM_State_OptimalJump(_controlFSMData, jump::cheetah::OptimalJumpCore::Options()) {}

template <typename T>
FSM_State_OptimalJump<T>::FSM_State_OptimalJump(ControlFSMData<T>* _controlFSMData,
                                                jump::cheetah::OptimalJumpCore::Options options)
    : FSM_State<T>(_controlFSMData, FSM_StateName::OPTIMAL_JUMP, "OPTIMAL_JUMP"),
      core_(withDt(options, _controlFSMData->controlParameters->controller_dt)) {
  // The jump state checks the attitude against the plan itself (a flip is far from level); Cheetah's
  // level-orientation check would stop every flip.
  this->checkSafeOrientation = false;
  // The commands are joint-level (kpCartesian = kdCartesian = 0, no foot force): nothing for these to check.
  this->checkPDesFoot = false;
  this->checkForceFeedForward = false;
  if (!core_.hasLibrary())
    std::cout << "[FSM_State_OptimalJump] no trajectory library (set JUMP_LIBRARY_DIR): every jump is refused\n";
}

template <typename T>
void FSM_State_OptimalJump<T>::readSensors() {
  time_ += static_cast<double>(this->_data->controlParameters->controller_dt);
  sensors_.time = time_;
  for (int leg = 0; leg < 4; ++leg) {
    const LegControllerData<T>& d = this->_data->_legController->datas[leg];
    for (int j = 0; j < 3; ++j) {
      sensors_.q[leg * 3 + j] = static_cast<double>(d.q[j]);
      sensors_.qd[leg * 3 + j] = static_cast<double>(d.qd[j]);
      sensors_.tau_est[leg * 3 + j] = static_cast<double>(d.tauEstimate[j]);
    }
  }
  const StateEstimate<T>& se = this->_data->_stateEstimator->getResult();
  for (int k = 0; k < 4; ++k) sensors_.orientation_wxyz[k] = static_cast<double>(se.orientation[k]);
  for (int k = 0; k < 3; ++k) {
    sensors_.omega_body[k] = static_cast<double>(se.omegaBody[k]);
    sensors_.accel_body[k] = static_cast<double>(se.aBody[k]);
    sensors_.position_world[k] = static_cast<double>(se.position[k]);
    sensors_.velocity_world[k] = static_cast<double>(se.vWorld[k]);
  }
  sensors_.has_position = true;  // Cheetah's estimator (or cheater mode) gives position and velocity
}

template <typename T>
void FSM_State_OptimalJump<T>::writeCommands() {
  for (int leg = 0; leg < 4; ++leg) {
    LegControllerCommand<T>& c = this->_data->_legController->commands[leg];
    c.zero();
    for (int j = 0; j < 3; ++j) {
      const int i = leg * 3 + j;
      c.qDes[j] = static_cast<T>(command_.q_des[i]);
      c.qdDes[j] = static_cast<T>(command_.qd_des[i]);
      c.tauFeedForward[j] = static_cast<T>(command_.tau_ff[i]);
      c.kpJoint(j, j) = static_cast<T>(command_.kp[i]);
      c.kdJoint(j, j) = static_cast<T>(command_.kd[i]);
    }
  }
}

template <typename T>
void FSM_State_OptimalJump<T>::onEnter() {
  this->nextStateName = this->stateName;
  this->transitionData.zero();
  const MIT_UserParameters& p = *this->_data->userParameters;
  std::string why;
  core_.select(static_cast<int>(p.jump_family), p.jump_distance, p.jump_rotation, p.jump_landing_height, &why);
  readSensors();
  core_.enter(sensors_);
  if (core_.status() == jump::cheetah::AdapterStatus::kRefused)
    std::cout << "[FSM_State_OptimalJump] jump refused: " << core_.message() << "\n";
  else
    std::cout << "[FSM_State_OptimalJump] jumping: " << core_.selectedEntry() << "\n";
}

template <typename T>
void FSM_State_OptimalJump<T>::run() {
  readSensors();
  const jump::cheetah::AdapterStatus before = core_.status();
  core_.run(sensors_, &command_);
  writeCommands();
  if (before != jump::cheetah::AdapterStatus::kFault && core_.status() == jump::cheetah::AdapterStatus::kFault)
    std::cout << "[FSM_State_OptimalJump] fault, damping: " << core_.message() << "\n";
}

template <typename T>
FSM_StateName FSM_State_OptimalJump<T>::checkTransition() {
  using jump::cheetah::AdapterStatus;
  RobotControlParameters& params = *this->_data->controlParameters;
  const int mode = static_cast<int>(params.control_mode);
  this->nextStateName = this->stateName;
  switch (core_.status()) {
    case AdapterStatus::kCompleted:
    case AdapterStatus::kRefused:
      // Back to the stand; the mode follows so that BALANCE_STAND does not start the jump again.
      if (mode == K_PASSIVE) {
        this->nextStateName = FSM_StateName::PASSIVE;
      } else {
        params.control_mode = K_BALANCE_STAND;
        this->nextStateName = FSM_StateName::BALANCE_STAND;
      }
      break;
    case AdapterStatus::kFault:
      if (mode == K_PASSIVE) this->nextStateName = FSM_StateName::PASSIVE;
      if (mode == K_RECOVERY_STAND) this->nextStateName = FSM_StateName::RECOVERY_STAND;
      break;
    case AdapterStatus::kIdle:
    case AdapterStatus::kRunning:
      if (mode == K_PASSIVE) this->nextStateName = FSM_StateName::PASSIVE;  // e-stop
      break;
  }
  return this->nextStateName;
}

template <typename T>
TransitionData<T> FSM_State_OptimalJump<T>::transition() {
  // One tick: keep commanding (the hold of the stand, or damping) while the FSM switches.
  run();
  this->transitionData.done = true;
  return this->transitionData;
}

template <typename T>
void FSM_State_OptimalJump<T>::onExit() {
  core_.exit();
}

// Cheetah-Software instantiates its states for float (and some for double).
template class FSM_State_OptimalJump<float>;
template class FSM_State_OptimalJump<double>;
