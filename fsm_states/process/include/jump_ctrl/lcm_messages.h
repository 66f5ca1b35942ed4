#pragma once
// Conversions between the controller's types and the LCM messages (lcm-types/, docs/lcm-channels.md).
#include <string>

#include "fsm_command_lcmt.hpp"
#include "jump_command_lcmt.hpp"
#include "jump_status_lcmt.hpp"
#include "leg_control_command_lcmt.hpp"
#include "leg_control_data_lcmt.hpp"
#include "state_estimator_lcmt.hpp"

#include "jump_fsm/jump_controller.h"

namespace jump::fsm {

// Message -> task. The family number passes through unchecked (the controller refuses unknown families);
// false with *why when the message cannot become a task: a target component off the family's axis, a bad
// obstacle count or kind.
bool taskFromCommand(const jump_command_lcmt& msg, JumpTask* task, std::string* why);
jump_command_lcmt commandFromTask(const JumpTask& task, int32_t sequence, int64_t timestamp_us);

// Status fields the process adds to the controller's.
struct ProcessStatus {
  int32_t fsm_command_sequence = 0;
  std::string fsm_command_response;
  int32_t commands_received = 0;
  int32_t loop_overruns = 0;
  std::string command_auth;         // "hmac-sha256", "insecure" or "no key"
  int32_t auth_refused = 0;         // commands refused before the controller saw them
  std::string auth_refusal;         // why the last of them was
  bool armed = false;
  double arm_remaining = 0;         // s
  std::string disarm_reason;
  int64_t loop_ticks_timed = 0;     // paced ticks counted in the lateness statistics
  double loop_lateness_p50 = 0;     // s, wake-up lateness of the loop (tick start - deadline)
  double loop_lateness_p99 = 0;     // s
  double loop_lateness_max = 0;     // s
  // Online planning (online_planning.h); the message points into the result the process holds.
  bool online_planning = false;
  int32_t online_state = 0;         // OnlineState
  int32_t online_sequence = 0;
  int64_t online_evaluations = 0;
  bool online_feasible = false;
  double online_best_fitness = 0;
  double online_seconds = 0;
  const char* online_message = "";
};
jump_status_lcmt statusMessage(const JumpStatus& s, const ProcessStatus& p, int64_t timestamp_us);
leg_control_data_lcmt legDataMessage(const ControllerData& d);
leg_control_command_lcmt legCommandMessage(const ControllerData& d);
state_estimator_lcmt stateEstimateMessage(const ControllerData& d);

// fsm_command_lcmt control_mode values that are not FSM modes: they arm and disarm jumps.
constexpr int32_t kArmCommand = 100;
constexpr int32_t kDisarmCommand = 101;

// "front_jump" etc. -> family number; -1 when unknown.
int familyNumber(const std::string& name);
// Wall clock, microseconds since the epoch.
int64_t wallMicros();

}  // namespace jump::fsm
