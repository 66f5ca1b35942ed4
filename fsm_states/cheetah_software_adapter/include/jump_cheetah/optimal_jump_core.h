#pragma once
// The Cheetah-Software-independent half of FSM_State_OptimalJump (FSM_State_OptimalJump.h next to this
// folder, docs/plugin.md): our FSM_State_Jump with its own LegController, StateEstimator and ControlFSMData,
// the safety checks our ControlFSM wraps around it, and the jump request checks of JumpController.
//
// The interface is plain arrays (no Eigen, no project types beyond forward declarations) and C++11, so that
// the Cheetah-Software side, compiled as C++14 with its own Eigen and warning flags, only passes numbers
// across; the implementation (C++17, our Eigen) stays inside the library. Joint index
// i = 3 * leg + joint, legs and joints in Cheetah-Software's order (FR, FL, RR, RL; ab/ad, hip, knee) and
// sign conventions, which are ours. Units SI, angles rad.
//
// Use: select() a task, enter() with the current sensors, then run() every control tick until status() is
// no longer kRunning; exit() when the Cheetah FSM leaves the state. run() allocates nothing and does no I/O.
#include <memory>
#include <string>

namespace jump {
struct RobotModel;
class TrajectoryLibrary;
namespace fsm {
struct ControllerConfig;
}  // namespace fsm
}  // namespace jump

namespace jump {
namespace cheetah {

constexpr int kAdapterJoints = 12;

// What the Cheetah-Software side measured this tick.
struct AdapterSensors {
  double time = 0;                       // s, monotonic (the adapter's clock of the state)
  double q[kAdapterJoints] = {};         // rad          (LegControllerData::q)
  double qd[kAdapterJoints] = {};        // rad/s        (LegControllerData::qd)
  double tau_est[kAdapterJoints] = {};   // Nm           (LegControllerData::tauEstimate)
  double orientation_wxyz[4] = {1, 0, 0, 0};  // body -> world (StateEstimate::orientation, w first)
  double omega_body[3] = {};             // rad/s, body  (StateEstimate::omegaBody)
  double accel_body[3] = {};             // m/s^2, body, specific force (StateEstimate::aBody)
  bool has_position = false;             // position and velocity below are meaningful
  double position_world[3] = {};         // m            (StateEstimate::position)
  double velocity_world[3] = {};         // m/s          (StateEstimate::vWorld)
};

// Joint-level command for the motor drivers: tau = tau_ff + kp (q_des - q) + kd (qd_des - qd).
struct AdapterCommand {
  double q_des[kAdapterJoints] = {};
  double qd_des[kAdapterJoints] = {};
  double kp[kAdapterJoints] = {};
  double kd[kAdapterJoints] = {};
  double tau_ff[kAdapterJoints] = {};
};

enum class AdapterStatus : int {
  kIdle = 0,     // no jump entered yet
  kRunning,      // jumping (blend, push, flight, landing, settle)
  kCompleted,    // landed and standing: hand back to the stand
  kRefused,      // the jump did not start (message() says why); the stand is held
  kFault,        // a safety check failed (message()); damping commands are written
};
const char* adapterStatusName(AdapterStatus s);

class OptimalJumpCore {
 public:
  struct Options {
    // Files (defaults: the shipped configuration, jump::configDir()). Ignored where a pointer below is set.
    std::string robot_config;       // "" = jump::defaultRobotConfigPath()
    std::string controller_config;  // "" = jump::fsm::defaultControllerConfigPath()
    std::string library_dir;        // "" = $JUMP_LIBRARY_DIR, else none (every jump is refused)
    // In-process objects instead of files (copied for model and config; the library must outlive the core).
    const RobotModel* model = nullptr;
    const fsm::ControllerConfig* config = nullptr;
    const TrajectoryLibrary* library = nullptr;
    double dt = 0;                  // s, control period (Cheetah's controller_dt); 0 = the config's rate
    bool use_body_position = true;  // pass the estimator's position and velocity on (has_position)
  };

  // Loads what Options name; throws jump::ConfigError (a std::runtime_error) on bad files.
  explicit OptimalJumpCore(const Options& options);
  ~OptimalJumpCore();
  OptimalJumpCore(const OptimalJumpCore&) = delete;
  OptimalJumpCore& operator=(const OptimalJumpCore&) = delete;

  // Picks the library entry for a task (JumpFamily as int, see jump/jump_task.h; distance m, rotation rad,
  // landing height m). false + *why when the task is out of range or no entry fits. A selected task starts at
  // the next enter().
  bool select(int family, double distance, double rotation, double landing_height, std::string* why);
  // The jump state's onEnter with these sensors: starts the selected jump, or refuses (status kRefused).
  void enter(const AdapterSensors& sensors);
  // One control tick. `command` is always fully written.
  void run(const AdapterSensors& sensors, AdapterCommand* command);
  void exit();

  AdapterStatus status() const;
  const char* message() const;   // refusal or fault reason ("" otherwise)
  const char* stageName() const; // jump stage ("idle", "blend", "stance", "flight", "untuck", "landing", "settle")
  const char* selectedEntry() const;  // library entry id of the selected / last jump ("" = none)
  double dt() const;
  bool hasLibrary() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace cheetah
}  // namespace jump
