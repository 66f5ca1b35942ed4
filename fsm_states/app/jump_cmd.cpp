// jump_cmd: talk to jump_ctrl from a shell over LCM (docs/lcm-channels.md).
//   jump_cmd [--lcm-url URL] [--process-config jump_ctrl.yaml] [--key FILE] [--timeout S] COMMAND
//     mode passive|stand_up|balance_stand|damping [--seq N]
//     arm SECONDS [--seq N]          jumps are accepted for SECONDS (at most 30) of robot time
//     disarm [--seq N]
//     jump FAMILY [--distance M] [--rotation RAD] [--landing-height M] [--surface-start M]
//                 [--obstacle ground|aerial:START:END:HEIGHT]... [--seq N]
//     status
//     wait [--state NAME] [--standing] [--jumps N]
//     keygen FILE                    a new key file (mode 0600) for jump_ctrl --key and jump_cmd --key
// Commands are signed with the key of --key, else of command_auth.key_file in the process config, else sent
// unsigned (accepted only by jump_ctrl --insecure). docs/security.md
// Exit status: 0 accepted / condition met, 2 refused (the reason is printed), 1 no answer or bad usage.
// Without --seq a command uses the controller's last sequence number + 1 (read from its status).
#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <iostream>
#include <limits>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include <lcm/lcm-cpp.hpp>

#include "command_auth.h"
#include "lcm_messages.h"
#include "process_config.h"

namespace {
using Clock = std::chrono::steady_clock;
using namespace jump::fsm;

const char* kUsage =
    "usage: jump_cmd [--lcm-url URL] [--process-config FILE] [--key FILE] [--timeout S] COMMAND\n"
    "  mode passive|stand_up|balance_stand|damping [--seq N]\n"
    "  arm SECONDS [--seq N]\n"
    "  disarm [--seq N]\n"
    "  jump FAMILY [--distance M] [--rotation RAD] [--landing-height M] [--surface-start M]\n"
    "              [--obstacle ground|aerial:START:END:HEIGHT]... [--seq N]\n"
    "  status\n"
    "  wait [--state NAME] [--standing] [--jumps N]\n"
    "  keygen FILE\n";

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

void printStatus(const jump_status_lcmt& s) {
  std::cout << "state: " << s.fsm_state_name << "\n"
            << "control_mode: " << s.control_mode << "\n"
            << "operating_mode: " << s.operating_mode << "\n"
            << "stage: " << s.jump_stage_name << "\n"
            << "standing: " << (s.standing ? "true" : "false") << "\n"
            << "jumps_completed: " << s.jumps_completed << "\n"
            << "accepted_sequence: " << s.accepted_sequence << "\n"
            << "last_sequence_seen: " << s.last_sequence_seen << "\n"
            << "refused_sequence: " << s.refused_sequence << "\n"
            << "last_refusal: " << s.last_refusal << "\n"
            << "fsm_command_sequence: " << s.fsm_command_sequence << "\n"
            << "fsm_command_response: " << s.fsm_command_response << "\n"
            << "fault: " << s.fault << "\n"
            << "selected_entry: " << s.selected_entry << "\n"
            << "touchdown_detected: " << (s.touchdown_detected ? "true" : "false") << "\n"
            << "touchdown_time: " << s.touchdown_time << "\n"
            << "planned_touchdown_time: " << s.planned_touchdown_time << "\n"
            << "robot_time: " << s.robot_time << "\n"
            << "loop_overruns: " << s.loop_overruns << "\n"
            << "command_auth: " << s.command_auth << "\n"
            << "auth_refused: " << s.auth_refused << "\n"
            << "auth_refusal: " << s.auth_refusal << "\n"
            << "armed: " << (s.armed ? "true" : "false") << "\n"
            << "arm_remaining: " << s.arm_remaining << "\n"
            << "disarm_reason: " << s.disarm_reason << "\n"
            << "stop_latched: " << s.stop_latched << "\n"
            << "loop_ticks_timed: " << s.loop_ticks_timed << "\n"
            << "loop_lateness_p50: " << s.loop_lateness_p50 << "\n"
            << "loop_lateness_p99: " << s.loop_lateness_p99 << "\n"
            << "loop_lateness_max: " << s.loop_lateness_max << "\n";
}

bool parseObstacle(const std::string& text, jump::Obstacle* o) {
  std::stringstream ss(text);
  std::string kind, a, b, h;
  if (!std::getline(ss, kind, ':') || !std::getline(ss, a, ':') || !std::getline(ss, b, ':') || !std::getline(ss, h)) return false;
  if (kind != "ground" && kind != "aerial") return false;
  o->kind = kind == "ground" ? jump::Obstacle::Kind::kGround : jump::Obstacle::Kind::kAerial;
  o->start = std::atof(a.c_str());
  o->end = std::atof(b.c_str());
  o->height = std::atof(h.c_str());
  return true;
}

int usage(const std::string& err) {
  if (!err.empty()) std::cerr << "jump_cmd: " << err << "\n";
  std::cerr << kUsage;
  return 1;
}
}  // namespace

int main(int argc, char** argv) {
  std::vector<std::string> args(argv + 1, argv + argc);
  std::string url, process_config, key_path;
  double timeout = 3.0;
  size_t i = 0;
  for (; i < args.size() && args[i].rfind("--", 0) == 0; ++i) {
    if (args[i] == "--help") return usage(""), 0;
    if (i + 1 >= args.size()) return usage(args[i] + " needs a value");
    if (args[i] == "--lcm-url") url = args[++i];
    else if (args[i] == "--process-config") process_config = args[++i];
    else if (args[i] == "--key") key_path = args[++i];
    else if (args[i] == "--timeout") timeout = std::atof(args[++i].c_str());
    else return usage("unknown option " + args[i]);
  }
  if (i >= args.size()) return usage("no command");
  const std::string cmd = args[i++];
  try {
    if (cmd == "keygen") {
      if (i + 1 != args.size()) return usage("keygen needs exactly one FILE");
      jump::fsm::auth::writeNewKeyFile(args[i]);
      std::cout << "wrote a new key to " << args[i] << " (mode 0600)\n";
      return 0;
    }
    ProcessConfig pc = loadProcessConfig(process_config.empty() ? defaultProcessConfigPath() : process_config);
    if (!url.empty()) pc.lcm_url = url;
    if (key_path.empty()) key_path = pc.command_auth.key_file;
    std::optional<jump::fsm::auth::Key> key;
    if (!key_path.empty()) key = jump::fsm::auth::loadKeyFile(key_path);
    lcm::LCM lcm(pc.lcm_url);
    if (!lcm.good()) throw std::runtime_error("cannot open LCM");
    StatusListener status(lcm, pc.channels.jump_status);
    const auto anyStatus = [](const jump_status_lcmt&) { return true; };

    if (cmd == "status") {
      if (!status.waitFor(timeout, anyStatus)) return std::cerr << "jump_cmd: no status from jump_ctrl\n", 1;
      printStatus(status.latest());
      return 0;
    }
    if (cmd == "wait") {
      std::string state;
      bool standing = false;
      int jumps = -1;
      for (; i < args.size(); ++i) {
        if (args[i] == "--state" && i + 1 < args.size()) state = args[++i];
        else if (args[i] == "--standing") standing = true;
        else if (args[i] == "--jumps" && i + 1 < args.size()) jumps = std::atoi(args[++i].c_str());
        else return usage("bad wait option " + args[i]);
      }
      const bool met = status.waitFor(timeout, [&](const jump_status_lcmt& s) {
        return (state.empty() || s.fsm_state_name == state) && (!standing || s.standing) &&
               (jumps < 0 || s.jumps_completed >= jumps);
      });
      if (status.have()) printStatus(status.latest());
      if (!met) std::cerr << "jump_cmd: condition not met within " << timeout << " s\n";
      return met ? 0 : 1;
    }

    // Commands: learn the sequence numbers and the message count from the controller's status first. A stop
    // (mode damping or passive) goes out even without a status: the controller takes it whatever its sequence.
    const bool stop_mode = cmd == "mode" && i < args.size() &&
                           (args[i] == "damping" || args[i] == "passive" || args[i] == "99" || args[i] == "0");
    const bool have_status = status.waitFor(stop_mode ? std::min(timeout, 0.2) : timeout, anyStatus);
    if (!have_status && !stop_mode) return std::cerr << "jump_cmd: no status from jump_ctrl\n", 1;
    const int received_before = have_status ? status.latest().commands_received : 0;
    const int accepted_before = have_status ? status.latest().requests_accepted : 0;
    const int auth_refused_before = have_status ? status.latest().auth_refused : 0;
    long seq = -1;
    // Sequence numbers are int32 on the wire: the next one after INT32_MAX does not exist.
    auto nextSequence = [&](long last) -> long {
      if (last < std::numeric_limits<int32_t>::max()) return last + 1;
      if (stop_mode) return 0;  // stops are never stale
      std::cerr << "jump_cmd: the controller has seen sequence " << last << " (INT32_MAX); restart jump_ctrl\n";
      return -1;
    };
    if (cmd == "mode" || cmd == "arm" || cmd == "disarm") {
      std::string name = cmd;
      int mode = -1;
      double arm_duration = 0;
      if (cmd == "arm") {
        if (i >= args.size()) return usage("arm needs a duration in seconds");
        arm_duration = std::atof(args[i++].c_str());
        mode = kArmCommand;
      } else if (cmd == "disarm") {
        mode = kDisarmCommand;
      } else {
        if (i >= args.size()) return usage("mode needs a name");
        name = args[i++];
        if (name == "passive") mode = 0;
        else if (name == "stand_up") mode = 1;
        else if (name == "balance_stand") mode = 3;
        else if (name == "damping") mode = 99;
        else mode = std::atoi(name.c_str());
      }
      for (; i < args.size(); ++i) {
        if (args[i] == "--seq" && i + 1 < args.size()) seq = std::atol(args[++i].c_str());
        else return usage("bad mode option " + args[i]);
      }
      if (seq < 0) seq = have_status ? nextSequence(status.latest().fsm_command_sequence) : 0;
      if (seq < 0) return 2;
      fsm_command_lcmt m{};
      m.timestamp_us = wallMicros();
      m.sequence = static_cast<int32_t>(seq);
      m.control_mode = mode;
      m.arm_duration = arm_duration;
      if (key) jump::fsm::auth::sign(*key, &m);
      lcm.publish(pc.channels.fsm_command, &m);
      if (!have_status) {
        std::cerr << "jump_cmd: sent mode " << name << " without a status from jump_ctrl: not confirmed\n";
        return 1;
      }
      if (!status.waitFor(timeout, [&](const jump_status_lcmt& s) { return s.commands_received > received_before; }))
        return std::cerr << "jump_cmd: no answer from jump_ctrl\n", 1;
      const jump_status_lcmt& s = status.latest();
      if ((s.fsm_command_sequence == seq || stop_mode) && s.fsm_command_response.empty()) {
        if (cmd == "arm") std::cout << "accepted: armed for " << s.arm_remaining << " s (sequence " << seq << ")\n";
        else std::cout << "accepted: " << (cmd == "mode" ? "mode " : "") << name << " (sequence " << seq << ")\n";
        return 0;
      }
      std::cout << "refused: " << s.fsm_command_response << "\n";
      return 2;
    }
    if (cmd == "jump") {
      if (i >= args.size()) return usage("jump needs a family");
      const std::string family = args[i++];
      jump::JumpTask task;
      const int f = familyNumber(family);
      task = f >= 0 ? jump::defaultTask(static_cast<jump::JumpFamily>(f)) : jump::JumpTask();
      int32_t family_number = f >= 0 ? f : std::atoi(family.c_str());
      for (; i < args.size(); ++i) {
        const std::string& k = args[i];
        if (i + 1 >= args.size()) return usage(k + " needs a value");
        const std::string v = args[++i];
        if (k == "--distance") task.distance = std::atof(v.c_str());
        else if (k == "--rotation") task.rotation = std::atof(v.c_str());
        else if (k == "--landing-height") task.landing_height = std::atof(v.c_str());
        else if (k == "--surface-start") task.landing_surface_start = std::atof(v.c_str());
        else if (k == "--seq") seq = std::atol(v.c_str());
        else if (k == "--obstacle") {
          jump::Obstacle o;
          if (!parseObstacle(v, &o) || !task.addObstacle(o)) return usage("bad obstacle " + v);
        } else return usage("unknown jump option " + k);
      }
      if (seq < 0) seq = nextSequence(status.latest().last_sequence_seen);
      if (seq < 0) return 2;
      jump_command_lcmt m = commandFromTask(task, static_cast<int32_t>(seq), wallMicros());
      m.family = family_number;
      if (key) jump::fsm::auth::sign(*key, &m);
      lcm.publish(pc.channels.jump_command, &m);
      if (!status.waitFor(timeout, [&](const jump_status_lcmt& s) { return s.commands_received > received_before; }))
        return std::cerr << "jump_cmd: no answer from jump_ctrl\n", 1;
      const jump_status_lcmt& s = status.latest();
      if (s.requests_accepted > accepted_before && s.accepted_sequence == seq) {
        std::cout << "accepted: " << family << " (sequence " << seq << ", entry " << s.selected_entry << ")\n";
        return 0;
      }
      std::cout << "refused: " << (s.auth_refused > auth_refused_before ? s.auth_refusal : s.last_refusal) << "\n";
      return 2;
    }
    return usage("unknown command " + cmd);
  } catch (const std::exception& e) {
    std::cerr << "jump_cmd: " << e.what() << "\n";
    return 1;
  }
}
