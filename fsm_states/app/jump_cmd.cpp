// jump_cmd: talk to jump_ctrl from a shell over LCM (docs/lcm-channels.md).
//   jump_cmd [--lcm-url URL] [--process-config jump_ctrl.yaml] [--key FILE] [--timeout S] COMMAND
//     mode passive|stand_up|balance_stand|damping [--seq N]
//     arm SECONDS [--seq N]          jumps are accepted for SECONDS (at most 30) of robot time
//     disarm [--seq N]
//     jump [FAMILY] [task flags: --preset, --family, --distance, --rotation, --landing-height,
//                   --landing-surface-start, --ground-obstacle S,E,H, --aerial-obstacle S,E,H] [--seq N]
//          [--online]                plan the task when the library misses it; waits up to --timeout for the plan
//     status [--json]
//     wait [--state NAME] [--standing] [--jumps N] [--json]
//     keygen FILE                    a new key file (mode 0600) for jump_ctrl --key and jump_cmd --key
// Commands are signed with the key of --key, else of command_auth.key_file in the process config, else sent
// unsigned (accepted only by jump_ctrl --insecure). docs/security.md
// Names are matched exactly (a mode, state, family or preset that is not in its table is bad usage, never a
// number) and numbers strictly: nothing is published for a bad command line.
// Exit status (README "Command line"): 0 accepted / condition met, 1 no answer or another runtime failure,
// 2 bad usage (nothing sent), 3 refused by jump_ctrl (the reason is printed).
// Without --seq a command uses the controller's last sequence number + 1 (read from its status).
#include <algorithm>
#include <chrono>
#include <cstdint>
#include <iostream>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include <lcm/lcm-cpp.hpp>

#include "jump_ctrl/command_auth.h"
#include "jump_cli/cli.h"
#include "jump_cli/json.h"
#include "jump_cli/task_flags.h"
#include "jump_ctrl/lcm_messages.h"
#include "jump_ctrl/online_planning.h"
#include "jump_ctrl/process_config.h"

namespace {
using Clock = std::chrono::steady_clock;
using namespace jump::fsm;
using jump::cli::Json;

class StatusListener {
 public:
  StatusListener(lcm::LCM& lcm, const std::string& channel) : lcm_(lcm) {
    sub_ = lcm_.subscribe(channel, &StatusListener::on, this);
  }
  ~StatusListener() { lcm_.unsubscribe(sub_); }
  // Handles messages until `pred(latest)` holds or the timeout passes.
  template <class Pred>
  bool waitFor(double timeout_s, Pred pred) {
    const auto end = Clock::now() + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(timeout_s));
    while (true) {
      if (have_ && pred(latest_)) return true;
      const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(end - Clock::now()).count();
      if (left <= 0) return false;
      lcm_.handleTimeout(static_cast<int>(std::min<long long>(left, 50)));
    }
  }
  const jump_status_lcmt& latest() const { return latest_; }
  bool have() const { return have_; }

 private:
  void on(const lcm::ReceiveBuffer*, const std::string&, const jump_status_lcmt* m) {
    latest_ = *m;
    have_ = true;
  }
  lcm::LCM& lcm_;
  lcm::Subscription* sub_;
  jump_status_lcmt latest_;
  bool have_ = false;
};

// The status fields jump_cmd prints, in this order: X(field) under its own name, NAMED(key, field) under key;
// booleans as true / false.
#define JUMP_CMD_STATUS_FIELDS(X, NAMED)                                                                        \
  NAMED(state, fsm_state_name) X(control_mode) X(operating_mode) NAMED(stage, jump_stage_name) X(standing)    \
  X(jumps_completed) X(accepted_sequence) X(last_sequence_seen) X(refused_sequence) X(last_refusal)            \
  X(fsm_command_sequence) X(fsm_command_response) X(fault) X(selected_entry) X(touchdown_detected)              \
  X(touchdown_time) X(planned_touchdown_time) X(robot_time) X(loop_overruns) X(command_auth) X(auth_refused)    \
  X(auth_refusal) X(armed) X(arm_remaining) X(disarm_reason) X(stop_latched) X(loop_ticks_timed)                \
  X(loop_lateness_p50) X(loop_lateness_p99) X(loop_lateness_max) X(online_planning)                            \
  NAMED(online_state, online_state_name) X(online_sequence) X(online_evaluations) X(online_feasible)            \
  X(online_best_fitness) X(online_seconds) X(online_message)

template <class T>
Json statusValue(const T& v) {
  return v;
}
Json statusValue(int8_t lcm_boolean) { return lcm_boolean != 0; }

Json statusJson(const jump_status_lcmt& s) {
  Json j;
#define JUMP_CMD_STATUS_NAMED(key, field) j[#key] = statusValue(s.field);
#define JUMP_CMD_STATUS_FIELD(field) JUMP_CMD_STATUS_NAMED(field, field)
  JUMP_CMD_STATUS_FIELDS(JUMP_CMD_STATUS_FIELD, JUMP_CMD_STATUS_NAMED)
#undef JUMP_CMD_STATUS_FIELD
#undef JUMP_CMD_STATUS_NAMED
  return j;
}

// "key: value" lines, or one JSON object.
void printStatus(const jump_status_lcmt& s, bool json) {
  const Json j = statusJson(s);
  if (json) return jump::cli::printJson(j);
  for (const auto& [key, value] : j.items())
    std::cout << key << ": " << (value.is_string() ? value.get<std::string>() : jump::cli::dumpJson(value)) << "\n";
}

// The modes jump_cmd sends (a jump goes out as a jump command, not a mode).
std::vector<std::string> sendableModes() {
  std::vector<std::string> names = controlModeNames();
  names.erase(std::remove(names.begin(), names.end(), std::string(controlModeName(ControlMode::kJump))), names.end());
  return names;
}

using jump::cli::kExitFailure;
using jump::cli::kExitOk;
using jump::cli::kExitRefused;
using jump::cli::kExitUsage;

// Everything the command line sets; the sub-command pointers say which one was given.
struct Options {
  std::string url, process_config, key_path;
  double timeout = 3.0;
  std::optional<int64_t> seq;
  std::string mode_name;
  double arm_seconds = 0;
  std::string family;
  jump::cli::TaskFlags task_flags;
  bool online = false;
  bool json = false;
  std::string state;
  bool standing = false;
  std::optional<int> jumps;
  std::string key_file;
  CLI::App *mode = nullptr, *arm = nullptr, *disarm = nullptr, *jump = nullptr;
  CLI::App *status = nullptr, *wait = nullptr, *keygen = nullptr;
};

void addGlobalOptions(CLI::App& app, Options* o) {
  app.require_subcommand(1);
  app.fallthrough();  // the options above are taken after the command too
  app.add_option("--lcm-url", o->url, "LCM URL (default: the process config's)");
  app.add_option("--process-config", o->process_config, "jump_ctrl's process YAML (default: config/process/jump_ctrl.yaml)");
  app.add_option("--key", o->key_path, "key file to sign commands with (default: command_auth.key_file of the process config)");
  app.add_option("--timeout", o->timeout, "seconds to wait for jump_ctrl's status and answer (default 3)")
      ->check(jump::cli::positive());
}

void addSeq(CLI::App* sub, Options* o) {
  sub->add_option("--seq", o->seq, "sequence number (default: the controller's last + 1)")
      ->check(jump::cli::range(0, std::numeric_limits<int32_t>::max()));
}

// mode, arm, disarm: the fsm_command channel.
void addFsmCommands(CLI::App& app, Options* o) {
  o->mode = app.add_subcommand("mode", "request a control mode");
  o->mode->add_option("NAME", o->mode_name, jump::cli::joinNames(sendableModes()))
      ->required()
      ->check(jump::cli::oneOf(sendableModes(), "mode"));
  addSeq(o->mode, o);
  o->arm = app.add_subcommand("arm", "accept jumps for SECONDS of robot time (at most 30)");
  o->arm->add_option("SECONDS", o->arm_seconds, "s")->required()->check(jump::cli::positive());
  addSeq(o->arm, o);
  o->disarm = app.add_subcommand("disarm", "stop accepting jumps");
  addSeq(o->disarm, o);
}

void addJumpCommand(CLI::App& app, Options* o) {
  o->jump = app.add_subcommand("jump", "request a jump: FAMILY or the task flags");
  o->jump->add_option("FAMILY", o->family, "motion family (the same as --family)")
      ->check(jump::cli::oneOf(jump::cli::familyNames(), "family"));
  jump::cli::addTaskFlags(*o->jump, &o->task_flags);
  addSeq(o->jump, o);
  o->jump->add_flag("--online", o->online,
                    "plan the task online when no library entry matches it within the selector's accuracy (jump_ctrl "
                    "online_planning); waits up to --timeout for the plan");
}

// status, wait, keygen: nothing goes to the controller.
void addQueryCommands(CLI::App& app, Options* o) {
  o->status = app.add_subcommand("status", "print the controller's status");
  o->status->add_flag("--json", o->json, "one JSON object");
  o->wait = app.add_subcommand("wait", "wait (up to --timeout) until the status meets every condition");
  o->wait->add_option("--state", o->state, "FSM state: " + jump::cli::joinNames(fsmStateNames()))
      ->check(jump::cli::oneOf(fsmStateNames(), "state"));
  o->wait->add_flag("--standing", o->standing, "the standing check holds");
  o->wait->add_option("--jumps", o->jumps, "at least N jumps completed")->check(jump::cli::nonNegative());
  o->wait->add_flag("--json", o->json, "print the last status as one JSON object");
  o->keygen = app.add_subcommand("keygen", "write a new key file (mode 0600) for jump_ctrl --key and jump_cmd --key");
  o->keygen->add_option("FILE", o->key_file, "the key file (must not exist)")->required();
}

// The jump's task, before anything goes out: a bad one is bad usage and nothing is sent. Returns kExitUsage or -1.
int resolveTask(Options* o, jump::JumpTask* task, std::string* task_name) {
  if (!o->family.empty()) {
    if (!o->task_flags.family.empty() || !o->task_flags.preset.empty()) {
      std::cerr << "jump_cmd: give the family once (FAMILY, --family or --preset)\n";
      return kExitUsage;
    }
    o->task_flags.family = o->family;
  }
  try {
    *task = jump::cli::taskFromFlags(o->task_flags);
  } catch (const jump::cli::UsageError& e) {
    std::cerr << "jump_cmd jump: " << e.what() << "\n";
    return kExitUsage;
  }
  *task_name = o->task_flags.preset.empty() ? o->task_flags.family : o->task_flags.preset;
  return -1;
}

bool anyStatus(const jump_status_lcmt&) { return true; }

// An open LCM link to jump_ctrl with the status listener and the signing key.
struct Link {
  const Options& o;
  const ProcessConfig& pc;
  const std::optional<jump::fsm::auth::Key>& key;
  lcm::LCM& lcm;
  StatusListener& listener;
};

int runStatus(Link& l) {
  if (!l.listener.waitFor(l.o.timeout, anyStatus)) return std::cerr << "jump_cmd: no status from jump_ctrl\n", kExitFailure;
  printStatus(l.listener.latest(), l.o.json);
  return kExitOk;
}

int runWait(Link& l) {
  const Options& o = l.o;
  const bool met = l.listener.waitFor(o.timeout, [&](const jump_status_lcmt& s) {
    return (o.state.empty() || s.fsm_state_name == o.state) && (!o.standing || s.standing) &&
           (!o.jumps || s.jumps_completed >= *o.jumps);
  });
  if (l.listener.have()) printStatus(l.listener.latest(), o.json);
  if (!met) std::cerr << "jump_cmd: condition not met within " << o.timeout << " s\n";
  return met ? kExitOk : kExitFailure;
}

// What a command learns from the controller's status before it goes out.
struct Before {
  bool stop_mode = false;  // mode damping or passive: goes out even without a status
  bool have_status = false;
  int received = 0, accepted = 0, auth_refused = 0;
};

// Commands learn the sequence numbers and the message count from the controller's status first. A stop
// (mode damping or passive) goes out even without a status: the controller takes it whatever its sequence.
Before learnBefore(Link& l) {
  Before b;
  b.stop_mode = *l.o.mode && (l.o.mode_name == controlModeName(ControlMode::kDamping) ||
                              l.o.mode_name == controlModeName(ControlMode::kPassive));
  b.have_status = l.listener.waitFor(b.stop_mode ? std::min(l.o.timeout, 0.2) : l.o.timeout, anyStatus);
  if (b.have_status) {
    b.received = l.listener.latest().commands_received;
    b.accepted = l.listener.latest().requests_accepted;
    b.auth_refused = l.listener.latest().auth_refused;
  }
  return b;
}

// Sequence numbers are int32 on the wire: the next one after INT32_MAX does not exist (-1).
int64_t nextSequence(int64_t last, bool stop_mode) {
  if (last < std::numeric_limits<int32_t>::max()) return last + 1;
  if (stop_mode) return 0;  // stops are never stale
  std::cerr << "jump_cmd: the controller has seen sequence " << last << " (INT32_MAX); restart jump_ctrl\n";
  return -1;
}

bool waitForAnswer(Link& l, const Before& b) {
  if (l.listener.waitFor(l.o.timeout, [&](const jump_status_lcmt& s) { return s.commands_received > b.received; }))
    return true;
  std::cerr << "jump_cmd: no answer from jump_ctrl\n";
  return false;
}

// mode, arm, disarm.
int runFsmCommand(Link& l, const Before& b) {
  const Options& o = l.o;
  std::string name = o.mode_name;
  int32_t control_mode = -1;
  double arm_duration = 0;
  if (*o.arm) {
    name = "arm";
    arm_duration = o.arm_seconds;
    control_mode = kArmCommand;
  } else if (*o.disarm) {
    name = "disarm";
    control_mode = kDisarmCommand;
  } else {
    control_mode = static_cast<int32_t>(*controlModeFromName(o.mode_name));  // checked by the parser
  }
  const int64_t sequence =
      o.seq ? *o.seq : b.have_status ? nextSequence(l.listener.latest().fsm_command_sequence, b.stop_mode) : 0;
  if (sequence < 0) return kExitFailure;
  fsm_command_lcmt m{};
  m.timestamp_us = wallMicros();
  m.sequence = static_cast<int32_t>(sequence);
  m.control_mode = control_mode;
  m.arm_duration = arm_duration;
  if (l.key) jump::fsm::auth::sign(*l.key, &m);
  l.lcm.publish(l.pc.channels.fsm_command, &m);
  if (!b.have_status) {
    std::cerr << "jump_cmd: sent mode " << name << " without a status from jump_ctrl: not confirmed\n";
    return kExitFailure;
  }
  if (!waitForAnswer(l, b)) return kExitFailure;
  const jump_status_lcmt& s = l.listener.latest();
  if ((s.fsm_command_sequence == sequence || b.stop_mode) && s.fsm_command_response.empty()) {
    if (*o.arm) std::cout << "accepted: armed for " << s.arm_remaining << " s (sequence " << sequence << ")\n";
    else std::cout << "accepted: " << (*o.mode ? "mode " : "") << name << " (sequence " << sequence << ")\n";
    return kExitOk;
  }
  std::cout << "refused: " << s.fsm_command_response << "\n";
  return kExitRefused;
}

// The answer to an accepted jump command: accepted (with the online plan), or why it was refused.
int reportJump(Link& l, const Before& b, int64_t sequence, const std::string& task_name) {
  const bool online = l.o.online;
  const jump_status_lcmt& s = l.listener.latest();
  if (s.requests_accepted > b.accepted && s.accepted_sequence == sequence) {
    std::cout << "accepted: " << task_name << " (sequence " << sequence << ", entry " << s.selected_entry << ")\n";
    if (online && s.online_sequence == sequence)
      std::cout << "online plan: " << s.online_evaluations << " evaluations, " << s.online_seconds << " s; "
                << s.online_message << "\n";
    return kExitOk;
  }
  if (online && s.online_sequence == sequence && !s.online_message.empty()) {
    std::cout << "refused: online plan: " << s.online_message << "\n";
    return kExitRefused;
  }
  std::cout << "refused: " << (s.auth_refused > b.auth_refused ? s.auth_refusal : s.last_refusal) << "\n";
  return kExitRefused;
}

int runJump(Link& l, const Before& b, const jump::JumpTask& task, const std::string& task_name) {
  const double timeout = l.o.timeout;
  const int64_t sequence = l.o.seq ? *l.o.seq : nextSequence(l.listener.latest().last_sequence_seen, b.stop_mode);
  if (sequence < 0) return kExitFailure;
  jump_command_lcmt m = commandFromTask(task, static_cast<int32_t>(sequence), wallMicros());
  m.online = l.o.online ? 1 : 0;
  if (l.key) jump::fsm::auth::sign(*l.key, &m);
  l.lcm.publish(l.pc.channels.jump_command, &m);
  if (!waitForAnswer(l, b)) return kExitFailure;
  const auto planning = [&](const jump_status_lcmt& s) {
    return s.online_sequence == sequence && s.online_state == static_cast<int32_t>(OnlineState::kPlanning);
  };
  if (l.o.online && planning(l.listener.latest())) {
    std::cout << "planning online (sequence " << sequence << ")" << std::endl;
    if (!l.listener.waitFor(timeout, [&](const jump_status_lcmt& s) { return !planning(s); }))
      return std::cerr << "jump_cmd: still planning after " << timeout << " s\n", kExitFailure;
  }
  return reportJump(l, b, sequence, task_name);
}

// Everything after the command line: keygen, or open the link and run the sub-command.
int run(Options& o, const jump::JumpTask& task, const std::string& task_name) {
  if (*o.keygen) {
    jump::fsm::auth::writeNewKeyFile(o.key_file);
    std::cout << "wrote a new key to " << o.key_file << " (mode 0600)\n";
    return kExitOk;
  }
  ProcessConfig pc = loadProcessConfig(o.process_config.empty() ? defaultProcessConfigPath() : o.process_config);
  if (!o.url.empty()) pc.lcm_url = o.url;
  if (o.key_path.empty()) o.key_path = pc.command_auth.key_file;
  std::optional<jump::fsm::auth::Key> key;
  if (!o.key_path.empty()) key = jump::fsm::auth::loadKeyFile(o.key_path);
  lcm::LCM lcm(pc.lcm_url);
  if (!lcm.good()) throw std::runtime_error("cannot open LCM");
  StatusListener listener(lcm, pc.channels.jump_status);
  Link l{o, pc, key, lcm, listener};
  if (*o.status) return runStatus(l);
  if (*o.wait) return runWait(l);
  const Before b = learnBefore(l);
  if (!b.have_status && !b.stop_mode) return std::cerr << "jump_cmd: no status from jump_ctrl\n", kExitFailure;
  if (*o.mode || *o.arm || *o.disarm) return runFsmCommand(l, b);
  return runJump(l, b, task, task_name);
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Talk to jump_ctrl over LCM: control modes, arming, jumps, status (docs/lcm-channels.md).", "jump_cmd"};
  Options o;
  addGlobalOptions(app, &o);
  addFsmCommands(app, &o);
  addJumpCommand(app, &o);
  addQueryCommands(app, &o);
  if (const int rc = jump::cli::parse(app, argc, argv); rc >= 0) return rc;

  jump::JumpTask task;
  std::string task_name;
  if (*o.jump) {
    if (const int rc = resolveTask(&o, &task, &task_name); rc >= 0) return rc;
  }
  try {
    return run(o, task, task_name);
  } catch (const std::exception& e) {
    std::cerr << "jump_cmd: " << e.what() << "\n";
    return kExitFailure;
  }
}
