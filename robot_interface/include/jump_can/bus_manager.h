#pragma once
// The 4 buses x 3 motors of the robot (docs/can-wiring.md): special frames to every motor (enter motor mode,
// set zero, exit), and the per-tick exchange: write every command, then collect every reply before a
// deadline. Keeps a link status per motor (lost after `missed_ticks_to_fault` consecutive ticks without a
// reply: a silent motor is detected within that many ticks, each bounded by the reply deadline) and
// counts every frame it refuses.
#include <array>
#include <chrono>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "jump/robot_model.h"
#include "jump_can/can_config.h"
#include "jump_can/can_socket.h"
#include "jump_can/motor_codec.h"

namespace jump {
namespace can {

struct MotorLink {
  bool enabled = false;    // answered enter-motor-mode and not exited
  bool link_ok = false;    // enabled and not lost
  int consecutive_missed = 0;
  uint64_t replies = 0;    // accepted replies
  uint64_t missed_ticks = 0;
  bool has_reply = false;
  MotorReply last_reply;   // motor frame
  std::chrono::steady_clock::time_point last_reply_time{};
};

// Frames refused or events seen on one bus.
struct BusCounters {
  uint64_t wrong_length = 0;    // replies with DLC other than 6 or 7
  uint64_t unknown_motor = 0;   // reply byte 0 names no motor of this bus
  uint64_t implausible = 0;     // decoded values beyond the joint's limits (reply_checks)
  uint64_t late_replies = 0;    // replies that arrived after their tick's deadline
  uint64_t duplicate_replies = 0;  // a second reply of one motor within a tick
  uint64_t malformed = 0;       // wrong frame size (e.g. CAN FD) at the socket
  uint64_t error_frames = 0;
  uint64_t bus_off_events = 0;
  uint64_t tx_queue_full = 0;
  uint64_t commands_clamped = 0;  // command fields outside the motor model's range (clamped)
  uint64_t socket_errors = 0;   // send/receive calls the kernel failed (interface down, adapter gone)
};
struct BusStatus {
  std::string interface;
  bool bus_off = false;       // latched until the bus manager is re-enabled
  // The socket failed (e.g. ENETDOWN: the adapter reset or the interface went down). Latched like bus_off;
  // the other buses go on, so their motors still get damping and exit-motor-mode.
  bool socket_failed = false;
  std::string last_error;     // description of the last error frame or socket error
  BusCounters counters;
};

struct TickReport {
  int replies = 0;          // of 12
  std::vector<int> missing; // motor indices (leg * 3 + joint) without a reply this tick
  std::chrono::nanoseconds round_trip{0};  // first send to last reply (or the deadline)
};

class BusManager {
 public:
  // Opens the 4 buses (throws CanError). `model` gives the joint limits for the reply plausibility checks.
  BusManager(const CanConfig& config, const RobotModel& model);
  // With the 4 buses already open (leg order), e.g. CanSocket::adopt of socketpair ends (tests, fuzzing).
  // Throws std::invalid_argument unless there are kNumLegs of them.
  BusManager(const CanConfig& config, const RobotModel& model, std::vector<CanSocket> buses);

  // Sends the special frame to every motor and waits for every answer (with retries). Returns the motors that
  // did not answer (empty: all did). Enter marks answering motors enabled with a fresh link; exit disables.
  std::vector<int> sendSpecialToAll(SpecialFrame which);

  // One control tick: drains late frames, sends the 12 commands (motor frame), collects replies until all 12
  // are in or the reply deadline passes, updates link status.
  TickReport exchange(const std::array<MotorCommand, kNumJoints>& commands);

  // Reads frames waiting on the buses without sending (error frames, late replies).
  void poll();

  const MotorLink& link(int motor) const { return links_[motor]; }
  const BusStatus& bus(int index) const { return buses_[index].status; }
  // Every motor enabled, answering, and no bus off.
  bool motorsOk() const;
  // One line per problem (lost links, buses off), empty when motorsOk().
  std::vector<std::string> problems() const;
  const CanConfig& config() const { return config_; }
  uint64_t ticks() const { return ticks_; }

 private:
  struct Bus {
    CanSocket socket;
    BusStatus status;
  };
  // Socket calls on bus `b` that latch a CanError as a socket fault instead of throwing it.
  bool sendOn(int b, uint32_t can_id, const uint8_t* data);
  bool receiveOn(int b, struct can_frame* frame);
  void socketFailed(int b, const std::exception& e);
  // Handles one received frame of bus `b`; returns the motor index it answered, or -1.
  int handleFrame(int b, const struct can_frame& frame, bool in_tick);
  bool plausible(int motor, const MotorReply& reply) const;
  int motorIndex(int bus, int motor_id) const;
  // Collects replies until every motor in `waiting` answered or `deadline`.
  void collect(std::vector<bool>* waiting, std::chrono::steady_clock::time_point deadline,
               std::chrono::steady_clock::time_point* last_reply, bool in_tick);

  void setLimits(const RobotModel& model);
  CanConfig config_;
  std::array<double, kNumJoints> q_min_{}, q_max_{}, qd_max_{};  // joint frame, with margins applied
  std::vector<Bus> buses_;
  std::array<MotorLink, kNumJoints> links_{};
  std::array<bool, kNumJoints> replied_this_tick_{};
  uint64_t ticks_ = 0;
};

}  // namespace can
}  // namespace jump
