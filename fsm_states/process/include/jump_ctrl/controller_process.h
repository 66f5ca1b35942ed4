#pragma once
// The jump_ctrl process around a JumpController: subscribes to the FSM and jump command channels, handles
// a bounded number of messages between two ticks, runs read -> runOnce -> write -> advance, publishes jump
// status, leg control data / command and the state estimate at their rates (robot time), and keeps a
// fixed absolute-time rate with overrun warnings (or runs as fast as possible for simulation). Commands pass
// the command policy (docs/security.md) before the controller sees them; jumps also need an arm.
#include <lcm/lcm-cpp.hpp>

#include <atomic>
#include <optional>
#include <string>

#include "jump_ctrl/arming.h"
#include "jump_ctrl/command_auth.h"
#include "jump/robot_bridge.h"
#include "jump_fsm/jump_controller.h"
#include "jump_ctrl/lcm_messages.h"
#include "jump_ctrl/online_planning.h"
#include "jump_ctrl/process_config.h"
#include "jump_ctrl/realtime.h"

namespace jump::fsm {

struct RunLimits {
  double duration = 0;          // s of robot time; <= 0: until stopped
  uint32_t exit_after_jumps = 0;  // > 0: stop once this many jumps completed and the robot stands again
  const std::atomic<bool>* stop = nullptr;
};

// Which LCM commands reach the controller. kAuthenticated: those with a valid MAC, a timestamp inside the
// window and a fresh sequence. kNoKey: damping only (the safe default when no key is configured). kInsecure:
// every command, unsigned (tests and the simulator; jump_ctrl --insecure).
struct CommandPolicy {
  enum class Mode { kNoKey, kAuthenticated, kInsecure };
  Mode mode = Mode::kNoKey;
  auth::Key key{};
  double timestamp_window = 0.5;  // s
  static CommandPolicy insecure() { return {Mode::kInsecure, {}, 0.5}; }
  static CommandPolicy authenticated(const auth::Key& k, double window) { return {Mode::kAuthenticated, k, window}; }
};
const char* commandPolicyName(CommandPolicy::Mode m);  // "hmac-sha256", "insecure", "no key"

class ControllerProcess {
 public:
  ControllerProcess(lcm::LCM& lcm, RobotBridge& bridge, JumpController& controller, const ProcessConfig& config,
                    const CommandPolicy& policy);
  ~ControllerProcess();
  // Runs until a limit is reached; returns the number of ticks.
  long run(const RunLimits& limits);
  // One iteration without pacing (tests): commands, tick, publishing.
  void step();
  // The process requests `task` itself at the first tick the controller stands in BALANCE_STAND (retried each
  // tick until accepted), so a jump starts at the same robot time on every back end and every run.
  void scheduleJump(const JumpTask& task) { scheduled_jump_ = task; }
  // Jump commands with `online` set plan a task the library misses on `planner`'s worker (null: online
  // planning off, such commands are refused). `planner` must outlive the process.
  void setOnlinePlanner(OnlinePlanner* planner);
  void publishStatus();
  const ProcessStatus& processStatus() const { return process_; }
  const Arming& arming() const { return arming_; }
  long overruns() const { return overruns_; }
  // Wake-up lateness of the paced loop (tick start - its deadline), every tick of run() with realtime on.
  const LatenessHistogram& lateness() const { return lateness_; }
  // Each tick's own wall time (step(), every tick of run()), and the part of it the loop's thread was not
  // running (wall - thread CPU time: preempted, interrupted, its virtual CPU descheduled, or blocked).
  const LatenessHistogram& tickWork() const { return tick_work_; }
  const LatenessHistogram& tickStall() const { return tick_stall_; }

 private:
  void onFsmCommand(const lcm::ReceiveBuffer*, const std::string&, const fsm_command_lcmt* msg);
  void onJumpCommand(const lcm::ReceiveBuffer*, const std::string&, const jump_command_lcmt* msg);
  // The command policy's gate: false with *why (the refusal is counted) when the message must not reach the
  // controller. Refused messages leave every sequence number alone: a forger cannot exhaust them.
  bool admit(const fsm_command_lcmt& m, bool is_stop, std::string* why);
  bool admit(const jump_command_lcmt& m, std::string* why);
  void refuseUnauthenticated(const std::string& why);
  std::string handleFsmCommand(const fsm_command_lcmt& m, bool known, ControlMode mode, bool stop);
  void pollCommands();
  void requestScheduledJump();
  void publishStreams(double robot_time);
  void handleOnlineJump(const JumpTask& task, uint32_t sequence);
  void serviceOnline();
  void playOnline(OnlineResult* r);

  lcm::LCM& lcm_;
  RobotBridge& bridge_;
  JumpController& ctrl_;
  ProcessConfig config_;
  CommandPolicy::Mode policy_;
  std::optional<auth::CommandVerifier> verifier_;
  Arming arming_;
  lcm::Subscription* fsm_sub_ = nullptr;
  lcm::Subscription* jump_sub_ = nullptr;
  ProcessStatus process_;
  RobotSensors sensors_;
  JointCommands commands_;
  double next_status_ = 0, next_data_ = 0, next_command_ = 0, next_estimate_ = 0;
  long overruns_ = 0;
  LatenessHistogram lateness_;
  LatenessHistogram tick_work_, tick_stall_;
  std::optional<JumpTask> scheduled_jump_;
  // Online planning, loop side: the result being played (or last played) and the last one taken.
  OnlinePlanner* online_ = nullptr;
  OnlineResult* online_playing_ = nullptr;
  OnlineResult* online_last_ = nullptr;
};

}  // namespace jump::fsm
