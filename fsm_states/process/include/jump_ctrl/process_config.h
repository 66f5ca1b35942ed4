#pragma once
// jump_ctrl process settings (config/controller/jump_ctrl.yaml): LCM URL, channel names, publish rates,
// command bounds, real-time loop, command authentication. Read once, validated (every problem listed, unknown
// keys included, one ConfigError).
#include <optional>
#include <string>

#include "jump_ctrl/realtime.h"

namespace jump::fsm {

struct ChannelNames {
  std::string fsm_command = "fsm_command";
  std::string jump_command = "jump_command";
  std::string jump_status = "jump_status";
  std::string leg_control_data = "leg_control_data";
  std::string leg_control_command = "leg_control_command";
  std::string state_estimator = "state_estimator";
};

struct PublishRates {
  double jump_status = 20;           // Hz of robot time, 0 = off
  double leg_control_data = 100;
  double leg_control_command = 100;
  double state_estimator = 100;
};

// docs/security.md. The key file is a path relative to the config file's folder unless absolute.
struct CommandAuthConfig {
  std::string key_file;              // empty = no key: only damping is accepted from LCM (or --insecure)
  double timestamp_window = 0.5;     // s, |controller wall clock - command timestamp| accepted
};

// Online planning of a task the library misses (docs/library.md, "Online planning"). `enabled` unset: the
// back end decides (on for sim, off for can and test).
struct OnlinePlanningConfig {
  std::optional<bool> enabled;       // online_planning
  long budget = 0;                   // online_planning_budget: evaluations, 0 = the planner config's
};

struct ProcessConfig {
  std::string lcm_url;               // empty = LCM default
  ChannelNames channels;
  PublishRates rates;
  int max_messages_per_tick = 4;
  int subscription_queue_capacity = 16;
  double overrun_warning_interval = 1.0;  // s
  bool realtime = true;
  RealtimeOptions scheduling;        // SCHED_FIFO, CPU affinity, mlockall (realtime.h; off by default)
  CommandAuthConfig command_auth;
  OnlinePlanningConfig online_planning;
};

ProcessConfig loadProcessConfig(const std::string& path);
std::string defaultProcessConfigPath();  // $JUMP_CONFIG_DIR/controller/jump_ctrl.yaml

}  // namespace jump::fsm
