#pragma once
// Cheetah-Software's FSM_State interface (FSM_States/FSM_State.h): onEnter, run, checkTransition,
// transition, onExit; the ControlFSM wraps safety checks around run(). Ours is not a template: only double
// is ever used here (Cheetah-Software instantiates float only, too). ControlFSMData bundles what every state
// reads and writes, as Cheetah-Software's ControlFSMData does.
#include <cstdint>

#include "jump/jump_task.h"
#include "jump/trajectory_library.h"
#include "jump_fsm/controller_config.h"
#include "jump_fsm/fixed_string.h"
#include "jump_fsm/jump_controller_enums.h"
#include "jump_fsm/leg_controller.h"
#include "jump_fsm/state_estimator.h"

namespace jump::fsm {

// The accepted jump command waiting for (or being executed by) the jump state.
struct JumpRequest {
  bool pending = false;  // accepted, jump state not yet entered
  bool active = false;   // the jump state is executing it
  JumpTask task;
  uint32_t sequence = 0;
  Selection selection;   // chosen library entry (pointers into the library)
};

// What the states report (read by JumpController::status()). Fixed size: written inside the loop.
struct FsmReport {
  FixedString<160> refusal;   // last refusal from inside the loop (jump start refused)
  bool refusal_new = false;   // set when `refusal` was written this tick (the controller collects it)
  FixedString<160> fault;     // why we went to Damping
  JumpStage stage = JumpStage::kIdle;
  double stage_time = 0;
  bool touchdown_detected = false;
  double touchdown_time = 0;
  double planned_touchdown_time = 0;
  uint32_t jumps_completed = 0;
  bool standing = false;
  double standing_since = -1;  // s, clock time the standing check started to pass (-1: not standing)
};

struct ControlFSMData {
  const RobotModel* model = nullptr;
  const ControllerConfig* config = nullptr;
  const TrajectoryLibrary* library = nullptr;
  LegController* legController = nullptr;
  const StateEstimator* stateEstimator = nullptr;
  double dt = 0.001;   // s, control period
  double time = 0;     // s, back-end clock of this tick
  ControlMode desiredMode = ControlMode::kPassive;  // Cheetah-Software controlParameters->control_mode
  JumpRequest jump;
  FsmReport report;
};

struct TransitionData {
  bool done = false;
};

class FSM_State {
 public:
  FSM_State(ControlFSMData* data, FsmStateName name, const char* label) : stateName(name), stateString(label), data_(data) {}
  virtual ~FSM_State() = default;
  FSM_State(const FSM_State&) = delete;
  FSM_State& operator=(const FSM_State&) = delete;

  virtual void onEnter() = 0;
  virtual void run() = 0;
  // The state to go to next (its own name to stay).
  virtual FsmStateName checkTransition() = 0;
  // Called while the FSM is TRANSITIONING away from this state; default: one more run(), done.
  virtual TransitionData transition() {
    run();
    TransitionData t;
    t.done = true;
    return t;
  }
  virtual void onExit() {}
  // Pre-run safety check of the attitude. Default: roll and pitch within max_tilt_outside_rotation.
  virtual bool checkSafeOrientation(const char** why) const;

  const FsmStateName stateName;
  const char* const stateString;
  bool checkOrientation = true;  // Cheetah-Software checkSafeOrientation

 protected:
  const ControllerConfig& config() const { return *data_->config; }
  const StateEstimate& estimate() const { return data_->stateEstimator->estimate(); }
  LegController& legs() const { return *data_->legController; }
  // Next state for the requested control mode, or this state when the FSM table forbids it.
  FsmStateName stateForDesiredMode() const;
  double enterTime_ = 0;
  double timeInState() const { return data_->time - enterTime_; }
  void markEntered() { enterTime_ = data_->time; }
  ControlFSMData* data_;
};

// The FSM's transition table (one place): may the FSM go from `from` to the state of `mode`?
bool transitionAllowed(FsmStateName from, ControlMode mode, const char** why);
FsmStateName stateOfMode(ControlMode mode);

}  // namespace jump::fsm
