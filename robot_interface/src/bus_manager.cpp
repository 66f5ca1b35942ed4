#include "jump_can/bus_manager.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <stdexcept>

#include <linux/can/error.h>

#include "jump_can/joint_mapping.h"

namespace jump {
namespace can {
namespace {
using Clock = std::chrono::steady_clock;

CanSocketOptions motorBusOptions(uint32_t master_id) {
  CanSocketOptions o;
  o.filters = {exactStandardId(master_id)};  // replies only; commands of other senders are not ours
  o.receive_error_frames = true;
  return o;
}
}  // namespace

BusManager::BusManager(const CanConfig& config, const RobotModel& model) : config_(config) {
  setLimits(model);
  buses_.reserve(kNumLegs);
  for (int b = 0; b < kNumLegs; ++b) {
    Bus bus{CanSocket(config.bus_interfaces[b], motorBusOptions(config.master_id)), BusStatus{}};
    bus.status.interface = config.bus_interfaces[b];
    buses_.push_back(std::move(bus));
  }
}

BusManager::BusManager(const CanConfig& config, const RobotModel& model, std::vector<CanSocket> buses)
    : config_(config) {
  if (buses.size() != static_cast<size_t>(kNumLegs))
    throw std::invalid_argument("BusManager: " + std::to_string(buses.size()) + " buses, expected " +
                                std::to_string(kNumLegs));
  setLimits(model);
  buses_.reserve(kNumLegs);
  for (CanSocket& s : buses) {
    Bus bus{std::move(s), BusStatus{}};
    bus.status.interface = bus.socket.interface();
    buses_.push_back(std::move(bus));
  }
}

void BusManager::setLimits(const RobotModel& model) {
  const CanConfig& config = config_;
  for (int m = 0; m < kNumJoints; ++m) {
    const int j = m % kJointsPerLeg;
    const int leg = m / kJointsPerLeg;
    // Joint limits are given per joint type with ab/ad as for a left leg; mirror ab/ad for right legs.
    double lo = model.q_min[j], hi = model.q_max[j];
    if (j == kAbad && sideSign(leg) < 0) {
      lo = -model.q_max[j];
      hi = -model.q_min[j];
    }
    q_min_[m] = lo - config.reply_checks.position_margin_rad;
    q_max_[m] = hi + config.reply_checks.position_margin_rad;
    qd_max_[m] = model.qd_max[j] * config.reply_checks.velocity_limit_factor;
  }
}

void BusManager::socketFailed(int b, const std::exception& e) {
  BusStatus& st = buses_[b].status;
  ++st.counters.socket_errors;
  st.socket_failed = true;
  st.last_error = e.what();
}

bool BusManager::sendOn(int b, uint32_t can_id, const uint8_t* data) {
  Bus& bus = buses_[b];
  try {
    if (bus.socket.send(can_id, data, kCommandLength)) return true;
    bus.status.counters.tx_queue_full = bus.socket.txQueueFull();
  } catch (const CanError& e) {
    socketFailed(b, e);
  }
  return false;
}

bool BusManager::receiveOn(int b, struct can_frame* frame) {
  try {
    return buses_[b].socket.receive(frame);
  } catch (const CanError& e) {
    socketFailed(b, e);
    return false;
  }
}

int BusManager::motorIndex(int bus, int motor_id) const {
  for (int j = 0; j < kJointsPerLeg; ++j) {
    const int m = bus * kJointsPerLeg + j;
    if (config_.motors[m].motor_id == static_cast<uint32_t>(motor_id)) return m;
  }
  return -1;
}

bool BusManager::plausible(int m, const MotorReply& r) const {
  const JointState s = toJoint(config_.motors[m].map, r);
  return std::isfinite(s.q) && s.q >= q_min_[m] && s.q <= q_max_[m] && std::abs(s.qd) <= qd_max_[m];
}

int BusManager::handleFrame(int b, const struct can_frame& f, bool in_tick) {
  BusStatus& st = buses_[b].status;
  if (f.can_id & CAN_ERR_FLAG) {
    const BusErrorInfo e = decodeErrorFrame(f);
    ++st.counters.error_frames;
    st.last_error = e.description;
    if (e.bus_off) {
      ++st.counters.bus_off_events;
      st.bus_off = true;
    }
    return -1;
  }
  MotorReply reply;
  if (decodeReply(f.data, f.can_dlc, config_.motors[b * kJointsPerLeg].ranges, &reply) != DecodeError::kNone) {
    ++st.counters.wrong_length;
    return -1;
  }
  const int m = motorIndex(b, reply.motor_id);
  if (m < 0) {
    ++st.counters.unknown_motor;
    return -1;
  }
  // Decode again with this motor's own model (models may differ within a bus).
  decodeReply(f.data, f.can_dlc, config_.motors[m].ranges, &reply);
  if (!plausible(m, reply)) {
    ++st.counters.implausible;
    return -1;
  }
  if (!in_tick) {
    ++st.counters.late_replies;
    return -1;
  }
  if (replied_this_tick_[m]) {
    ++st.counters.duplicate_replies;
    return -1;
  }
  replied_this_tick_[m] = true;
  MotorLink& l = links_[m];
  l.has_reply = true;
  l.last_reply = reply;
  l.last_reply_time = Clock::now();
  ++l.replies;
  return m;
}

void BusManager::collect(std::vector<bool>* waiting, Clock::time_point deadline, Clock::time_point* last_reply,
                         bool in_tick) {
  // A failed socket stays readable (POLLERR) and would spin this loop: ppoll ignores negative fds.
  std::vector<int> fds;
  for (const Bus& b : buses_) fds.push_back(b.status.socket_failed ? -1 : b.socket.fd());
  auto anyWaiting = [&] { return std::any_of(waiting->begin(), waiting->end(), [](bool w) { return w; }); };
  while (anyWaiting()) {
    const auto now = Clock::now();
    if (now >= deadline) break;
    const std::vector<bool> readable = waitAnyReadable(fds, deadline - now);
    for (int b = 0; b < kNumLegs; ++b) {
      if (!readable[b]) continue;
      struct can_frame f;
      while (receiveOn(b, &f)) {
        const int m = handleFrame(b, f, in_tick);
        if (m >= 0 && (*waiting)[m]) {
          (*waiting)[m] = false;
          if (last_reply) *last_reply = Clock::now();
        }
      }
      if (buses_[b].status.socket_failed) fds[b] = -1;
    }
  }
  for (int b = 0; b < kNumLegs; ++b) buses_[b].status.counters.malformed = buses_[b].socket.malformedReceived();
}

void BusManager::poll() {
  for (int b = 0; b < kNumLegs; ++b) {
    struct can_frame f;
    while (receiveOn(b, &f)) handleFrame(b, f, /*in_tick=*/false);
    buses_[b].status.counters.malformed = buses_[b].socket.malformedReceived();
  }
}

std::vector<int> BusManager::sendSpecialToAll(SpecialFrame which) {
  poll();
  if (which == SpecialFrame::kEnterMotorMode) {
    for (Bus& b : buses_) b.status.bus_off = b.status.socket_failed = false;  // a fresh start of the motors
  }
  const CommandPayload payload = specialFramePayload(which);
  std::vector<bool> waiting(kNumJoints, true);
  for (int attempt = 0; attempt < config_.timing.special_frame_attempts; ++attempt) {
    replied_this_tick_.fill(false);
    for (int m = 0; m < kNumJoints; ++m) {
      if (!waiting[m]) continue;
      sendOn(config_.motors[m].bus, config_.motors[m].motor_id, payload.data());  // one failing bus stops no other
    }
    const auto deadline =
        Clock::now() + std::chrono::duration_cast<Clock::duration>(
                           std::chrono::duration<double>(config_.timing.special_frame_timeout_s));
    collect(&waiting, deadline, nullptr, /*in_tick=*/true);
    if (std::none_of(waiting.begin(), waiting.end(), [](bool w) { return w; })) break;
  }
  std::vector<int> missing;
  for (int m = 0; m < kNumJoints; ++m) {
    MotorLink& l = links_[m];
    if (waiting[m]) missing.push_back(m);
    if (which == SpecialFrame::kEnterMotorMode) {
      l.enabled = !waiting[m];
      l.link_ok = l.enabled;
      l.consecutive_missed = 0;
    } else if (which == SpecialFrame::kExitMotorMode) {
      l.enabled = false;
      l.link_ok = false;
    }
  }
  return missing;
}

TickReport BusManager::exchange(const std::array<MotorCommand, kNumJoints>& commands) {
  ++ticks_;
  poll();  // anything already waiting is late from the previous tick (or an error frame)
  replied_this_tick_.fill(false);
  const auto start = Clock::now();
  // Interleave across buses (motor slot 0 of every bus first) so the 4 buses transmit in parallel.
  for (int j = 0; j < kJointsPerLeg; ++j) {
    for (int b = 0; b < kNumLegs; ++b) {
      const int m = b * kJointsPerLeg + j;
      int clamped = 0;
      const CommandPayload p = encodeCommand(commands[m], config_.motors[m].ranges, &clamped);
      buses_[b].status.counters.commands_clamped += static_cast<uint64_t>(clamped > 0);
      sendOn(b, config_.motors[m].motor_id, p.data());
    }
  }
  std::vector<bool> waiting(kNumJoints, true);
  auto last_reply = start;
  const auto deadline = start + std::chrono::duration_cast<Clock::duration>(
                                    std::chrono::duration<double>(config_.timing.reply_deadline_s));
  collect(&waiting, deadline, &last_reply, /*in_tick=*/true);

  TickReport report;
  for (int m = 0; m < kNumJoints; ++m) {
    MotorLink& l = links_[m];
    if (!waiting[m]) {
      ++report.replies;
      l.consecutive_missed = 0;
    } else {
      report.missing.push_back(m);
      ++l.missed_ticks;
      if (++l.consecutive_missed >= config_.timing.missed_ticks_to_fault) l.link_ok = false;
    }
  }
  report.round_trip = report.missing.empty() ? last_reply - start : Clock::now() - start;
  return report;
}

bool BusManager::motorsOk() const {
  for (const Bus& b : buses_) {
    if (b.status.bus_off || b.status.socket_failed) return false;
  }
  return std::all_of(links_.begin(), links_.end(), [](const MotorLink& l) { return l.link_ok; });
}

std::vector<std::string> BusManager::problems() const {
  std::vector<std::string> p;
  for (const Bus& b : buses_) {
    if (b.status.bus_off) p.push_back(b.status.interface + ": bus-off (" + b.status.last_error + ")");
    if (b.status.socket_failed) p.push_back(b.status.interface + ": socket error (" + b.status.last_error + ")");
  }
  for (int m = 0; m < kNumJoints; ++m) {
    const MotorLink& l = links_[m];
    const MotorSlot& s = config_.motors[m];
    const std::string name = std::string(legName(s.leg)) + " " + (s.joint == 0 ? "abad" : s.joint == 1 ? "hip" : "knee") +
                             " (" + config_.bus_interfaces[s.bus] + " id " + std::to_string(s.motor_id) + ")";
    if (!l.enabled) p.push_back(name + ": not in motor mode");
    else if (!l.link_ok) p.push_back(name + ": link lost after " + std::to_string(l.consecutive_missed) + " silent ticks");
  }
  if (!p.empty()) {
    // What each bus refused so far: the reason a link looks silent is often here.
    for (const Bus& b : buses_) {
      const BusCounters& c = b.status.counters;
      p.push_back(b.status.interface + " refused: wrong_length " + std::to_string(c.wrong_length) + ", unknown_motor " +
                  std::to_string(c.unknown_motor) + ", implausible " + std::to_string(c.implausible) + ", late " +
                  std::to_string(c.late_replies) + ", duplicate " + std::to_string(c.duplicate_replies) +
                  ", error_frames " + std::to_string(c.error_frames) + ", tx_queue_full " +
                  std::to_string(c.tx_queue_full) + ", socket_errors " + std::to_string(c.socket_errors));
    }
  }
  return p;
}

}  // namespace can
}  // namespace jump
