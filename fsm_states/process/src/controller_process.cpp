#include "jump_ctrl/controller_process.h"

#include <poll.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <ctime>
#include <thread>

namespace jump::fsm {

const char* commandPolicyName(CommandPolicy::Mode m) {
  switch (m) {
    case CommandPolicy::Mode::kAuthenticated: return "hmac-sha256";
    case CommandPolicy::Mode::kInsecure: return "insecure";
    case CommandPolicy::Mode::kNoKey: return "no key";
  }
  return "unknown";
}

ControllerProcess::ControllerProcess(lcm::LCM& lcm, RobotBridge& bridge, JumpController& controller,
                                     const ProcessConfig& config, const CommandPolicy& policy)
    : lcm_(lcm), bridge_(bridge), ctrl_(controller), config_(config), policy_(policy.mode) {
  if (policy_ == CommandPolicy::Mode::kAuthenticated) verifier_.emplace(policy.key, policy.timestamp_window);
  process_.command_auth = commandPolicyName(policy_);
  fsm_sub_ = lcm_.subscribe(config_.channels.fsm_command, &ControllerProcess::onFsmCommand, this);
  jump_sub_ = lcm_.subscribe(config_.channels.jump_command, &ControllerProcess::onJumpCommand, this);
  // LCM keeps at most this many unhandled messages per channel and drops the rest: memory stays bounded
  // under a flood.
  fsm_sub_->setQueueCapacity(config_.subscription_queue_capacity);
  jump_sub_->setQueueCapacity(config_.subscription_queue_capacity);
}

ControllerProcess::~ControllerProcess() {
  if (online_) {
    if (online_last_ != online_playing_) online_->retire(online_last_);
    online_->retire(online_playing_);
  }
  lcm_.unsubscribe(fsm_sub_);
  lcm_.unsubscribe(jump_sub_);
}

namespace {
double threadCpuSeconds() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}
std::string verdictText(auth::Verdict v, const char* what, int32_t sequence, int64_t timestamp_us, int64_t now_us,
                        double window_s) {
  std::string t = std::string(what) + " sequence " + std::to_string(sequence) + ": " + auth::verdictName(v);
  if (v == auth::Verdict::kStaleTimestamp) {
    // Both are int64 microseconds; the difference as a double cannot overflow.
    const double off = (static_cast<double>(timestamp_us) - static_cast<double>(now_us)) * 1e-6;
    char b[96];
    std::snprintf(b, sizeof b, " (%+.3f s from the controller's clock, window %.3f s)", off, window_s);
    t += b;
  }
  return t;
}
}  // namespace

// No status is published for such a command: a flood of forgeries must not turn into a flood of status
// messages from the control loop's thread (it costs the loop overruns, docs/security.md). The periodic status
// reports the count and the last reason.
void ControllerProcess::refuseUnauthenticated(const std::string& why) {
  ++process_.auth_refused;
  process_.auth_refusal = why;
}

bool ControllerProcess::admit(const fsm_command_lcmt& m, bool is_stop, std::string* why) {
  if (policy_ == CommandPolicy::Mode::kInsecure) return true;
  if (policy_ == CommandPolicy::Mode::kNoKey) {
    if (m.control_mode == static_cast<int32_t>(ControlMode::kDamping)) return true;
    *why = "fsm_command: no key: only damping is accepted (jump_ctrl --key FILE, or --insecure)";
    return false;
  }
  const int64_t now = wallMicros();
  const auth::Verdict v = verifier_->check(m, now, is_stop);
  if (v == auth::Verdict::kAccepted) return true;
  *why = verdictText(v, "fsm_command", m.sequence, m.timestamp_us, now, verifier_->timestampWindow());
  return false;
}

bool ControllerProcess::admit(const jump_command_lcmt& m, std::string* why) {
  if (policy_ == CommandPolicy::Mode::kInsecure) return true;
  if (policy_ == CommandPolicy::Mode::kNoKey) {
    *why = "jump_command: no key: no jump is accepted (jump_ctrl --key FILE, or --insecure)";
    return false;
  }
  const int64_t now = wallMicros();
  const auth::Verdict v = verifier_->check(m, now);
  if (v == auth::Verdict::kAccepted) return true;
  *why = verdictText(v, "jump_command", m.sequence, m.timestamp_us, now, verifier_->timestampWindow());
  return false;
}

std::string ControllerProcess::handleFsmCommand(const fsm_command_lcmt& m, bool known, ControlMode mode, bool stop) {
  std::string why;
  if (m.sequence <= process_.fsm_command_sequence && !stop)
    return "stale or repeated fsm command sequence " + std::to_string(m.sequence);
  process_.fsm_command_sequence = std::max(process_.fsm_command_sequence, m.sequence);
  if (m.control_mode == kArmCommand) {
    arming_.arm(m.arm_duration, ctrl_.status(), &why);
  } else if (m.control_mode == kDisarmCommand) {
    arming_.disarm("disarm command");
  } else if (!known) {
    why = "unknown control mode " + std::to_string(m.control_mode);
  } else {
    if (!ctrl_.requestControlMode(mode, &why) && why.empty()) why = "refused";
    if (stop) arming_.disarm(std::string("stop command (") + controlModeName(mode) + ")");
  }
  return why;
}

void ControllerProcess::onFsmCommand(const lcm::ReceiveBuffer*, const std::string&, const fsm_command_lcmt* msg) {
  ++process_.commands_received;
  ControlMode mode;
  const bool known = controlModeFromInt(msg->control_mode, &mode);
  // Damping and passive stop the robot: the sequence filter never holds them back (a client that restarted its
  // counter, sends 0, or follows a sequence of INT32_MAX must still be able to stop it). With a key, a stop
  // must still be signed, fresh, and later than the last accepted stop (auth::CommandVerifier).
  const bool stop = known && (mode == ControlMode::kDamping || mode == ControlMode::kPassive);
  // Nothing may unwind through liblcm's C dispatch: an exception here is answered, not thrown.
  std::string why;
  try {
    if (!admit(*msg, stop, &why)) {
      refuseUnauthenticated(why);
      process_.fsm_command_response = why;
      return;
    }
    why = handleFsmCommand(*msg, known, mode, stop);
  } catch (const std::exception& e) {
    why = std::string("internal error: ") + e.what();
  }
  process_.fsm_command_response = why;
  publishStatus();
}

void ControllerProcess::onJumpCommand(const lcm::ReceiveBuffer*, const std::string&, const jump_command_lcmt* msg) {
  ++process_.commands_received;
  const uint32_t seq = msg->sequence > 0 ? static_cast<uint32_t>(msg->sequence) : 0u;
  JumpTask task;
  std::string why;
  try {
    if (!admit(*msg, &why)) return refuseUnauthenticated(why);
    if (!taskFromCommand(*msg, &task, &why)) ctrl_.rejectJump(seq, why, &why);
    else if (!arming_.armed()) ctrl_.rejectJump(seq, "not armed (arm first: fsm_command control_mode 100)", &why);
    else if (msg->online != 0) handleOnlineJump(task, seq);
    else ctrl_.requestJump(task, seq, &why);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "jump_ctrl: jump command %u: internal error: %s\n", seq, e.what());
  }
  publishStatus();
}

void ControllerProcess::pollCommands() {
  // At most max_messages_per_tick messages between two ticks; the rest wait (bounded by the queue capacity).
  pollfd pfd{lcm_.getFileno(), POLLIN, 0};
  for (int i = 0; i < config_.max_messages_per_tick; ++i) {
    if (::poll(&pfd, 1, 0) <= 0 || !(pfd.revents & POLLIN)) break;
    lcm_.handle();
  }
}

void ControllerProcess::publishStatus() {
  const JumpStatus s = ctrl_.status();
  process_.armed = arming_.armed();
  process_.arm_remaining = arming_.remaining(s.time);
  process_.disarm_reason = arming_.disarmReason();
  process_.loop_ticks_timed = lateness_.count();
  process_.loop_lateness_p50 = lateness_.quantile(0.5);
  process_.loop_lateness_p99 = lateness_.quantile(0.99);
  process_.loop_lateness_max = lateness_.max();
  const jump_status_lcmt m = statusMessage(s, process_, wallMicros());
  lcm_.publish(config_.channels.jump_status, &m);
}

void ControllerProcess::publishStreams(double t) {
  auto due = [t](double rate, double* next) {
    if (rate <= 0 || t + 1e-9 < *next) return false;
    *next = std::max(*next + 1.0 / rate, t);
    return true;
  };
  const ControllerData& d = ctrl_.data();
  if (due(config_.rates.leg_control_data, &next_data_)) {
    const leg_control_data_lcmt m = legDataMessage(d);
    lcm_.publish(config_.channels.leg_control_data, &m);
  }
  if (due(config_.rates.leg_control_command, &next_command_)) {
    const leg_control_command_lcmt m = legCommandMessage(d);
    lcm_.publish(config_.channels.leg_control_command, &m);
  }
  if (due(config_.rates.state_estimator, &next_estimate_)) {
    const state_estimator_lcmt m = stateEstimateMessage(d);
    lcm_.publish(config_.channels.state_estimator, &m);
  }
  if (due(config_.rates.jump_status, &next_status_)) publishStatus();
}

void ControllerProcess::requestScheduledJump() {
  if (!scheduled_jump_) return;
  const JumpStatus s = ctrl_.status();
  if (s.state != FsmStateName::kBalanceStand || !s.standing) return;
  // The next sequence number after anything seen so far: a jump command over LCM keeps its own order.
  std::string why;
  if (ctrl_.requestJump(*scheduled_jump_, s.last_sequence_seen + 1, &why)) {
    scheduled_jump_.reset();
    publishStatus();
  }
}

void ControllerProcess::step() {
  pollCommands();
  requestScheduledJump();
  const bool ok = bridge_.read(&sensors_);
  ctrl_.runOnce(sensors_, &commands_, ok);
  bridge_.write(commands_);
  bridge_.advance(ctrl_.dt());
  const JumpStatus s = ctrl_.status();
  arming_.update(s);
  serviceOnline();
  publishStreams(s.time);
}

long ControllerProcess::run(const RunLimits& limits) {
  using Clock = std::chrono::steady_clock;
  const auto period = std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(ctrl_.dt()));
  auto deadline = Clock::now() + period;
  auto last_warning = Clock::now() - std::chrono::hours(1);
  long overruns_since_warning = 0;
  long ticks = 0;
  const double t0 = ctrl_.status().time;
  while (!(limits.stop && limits.stop->load())) {
    const auto tick_start = Clock::now();
    const double cpu_start = threadCpuSeconds();
    step();
    const double work = std::chrono::duration<double>(Clock::now() - tick_start).count();
    tick_work_.add(work);
    tick_stall_.add(work - (threadCpuSeconds() - cpu_start));
    ++ticks;
    const JumpStatus s = ctrl_.status();
    if (limits.duration > 0 && s.time - t0 >= limits.duration) break;
    if (limits.exit_after_jumps > 0 && s.jumps_completed >= limits.exit_after_jumps && s.standing) break;
    if (!config_.realtime) continue;
    // Fixed absolute-time rate: sleep until this tick's deadline; a tick that ends past it is an overrun.
    // Lateness: how long after its deadline the next tick starts (the sleep's wake-up, or the overrun).
    const auto now = Clock::now();
    if (now > deadline) {
      ++overruns_;
      ++overruns_since_warning;
      process_.loop_overruns = static_cast<int32_t>(overruns_);
      const double late_ms = std::chrono::duration<double, std::milli>(now - deadline).count();
      lateness_.add(late_ms * 1e-3);
      if (now - last_warning > std::chrono::duration<double>(config_.overrun_warning_interval)) {
        std::fprintf(stderr, "jump_ctrl: control loop overrun at %.3f s (%ld in the last interval, latest %.3f ms late)\n",
                     s.time, overruns_since_warning, late_ms);
        last_warning = now;
        overruns_since_warning = 0;
      }
      // More than 10 periods behind: resynchronise instead of bursting to catch up.
      if (now - deadline > 10 * period) deadline = now;
    } else {
      std::this_thread::sleep_until(deadline);
      lateness_.add(std::chrono::duration<double>(Clock::now() - deadline).count());
    }
    deadline += period;
  }
  publishStatus();
  return ticks;
}

}  // namespace jump::fsm
