// The bus manager's frame intake (BusManager: receive, size checks, error frames, reply decoding, motor
// lookup, plausibility, late and duplicate replies, link status) over its real socket code: each of the 4
// buses is one end of a SOCK_SEQPACKET socketpair (CanSocket::adopt); a peer thread plays the motors. Input:
//   per tick: op (1 byte: 0 exchange, 1 enter motor mode, 2 poll) | 12 commands x 5 float32 (p v kp kd t) |
//   count (1 byte) | count frames of: flags (1: bit 0 reply after the commands, else waiting before the tick;
//   bits 1-3 size class) | bus (1) | can_id (4) | dlc (1) | data (8)
// The reply deadline is shortened so a tick without every reply costs milliseconds.
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <array>
#include <chrono>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <thread>
#include <vector>

#include <linux/can.h>

#include "fuzz_support.h"
#include "jump/robot_model.h"
#include "jump_can/bus_manager.h"
#include "jump_can/can_bridge.h"
#include "jump_can/can_config.h"

namespace {
using jump::can::BusManager;

struct Frame {
  uint8_t flags = 0;
  int bus = 0;
  struct canfd_frame f {};
};

jump::can::CanConfig fuzzConfig() {
  jump::can::CanConfig c = jump::can::loadCanConfig(jump::can::defaultCanConfigPath());
  c.timing.reply_deadline_s = 0.002;
  c.timing.special_frame_timeout_s = 0.002;
  c.timing.special_frame_attempts = 1;
  return c;
}

void writeFrame(int fd, const Frame& fr) {
  // Size classes: the classic frame, and sizes the socket code must refuse (CAN FD, short, empty).
  static constexpr size_t kSizes[8] = {CAN_MTU, CAN_MTU, CAN_MTU, CAN_MTU, CANFD_MTU, 8, 1, CAN_MTU + 1};
  const size_t n = kSizes[(fr.flags >> 1) & 7];
  (void)!::write(fd, &fr.f, n);
}

// The motors' side of one tick: read the 12 frames the bus manager sends (or give up), then answer.
void playMotors(const std::array<int, jump::kNumLegs>& peers, const std::vector<Frame>& replies) {
  int received = 0;
  const auto until = std::chrono::steady_clock::now() + std::chrono::milliseconds(50);
  while (received < jump::kNumJoints && std::chrono::steady_clock::now() < until) {
    pollfd p[jump::kNumLegs];
    for (int b = 0; b < jump::kNumLegs; ++b) p[b] = {peers[b], POLLIN, 0};
    if (::poll(p, jump::kNumLegs, 5) <= 0) continue;
    for (int b = 0; b < jump::kNumLegs; ++b) {
      if (!(p[b].revents & POLLIN)) continue;
      struct can_frame f;
      while (::read(peers[b], &f, sizeof f) > 0) ++received;
    }
  }
  for (const Frame& fr : replies) writeFrame(peers[fr.bus], fr);
}
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static const jump::RobotModel model = jump::loadRobotModel(jump::defaultRobotConfigPath());
  static const jump::can::CanConfig config = fuzzConfig();
  jump::fuzz::Bytes in(data, size);
  std::array<int, jump::kNumLegs> peers{};
  std::vector<jump::can::CanSocket> sockets;
  for (int b = 0; b < jump::kNumLegs; ++b) {
    int sv[2];
    if (::socketpair(AF_UNIX, SOCK_SEQPACKET | SOCK_NONBLOCK | SOCK_CLOEXEC, 0, sv) != 0) std::abort();
    sockets.push_back(jump::can::CanSocket::adopt(sv[0], "fuzz" + std::to_string(b)));
    peers[b] = sv[1];
  }
  {
    BusManager bm(config, model, std::move(sockets));
    for (int tick = 0; tick < 4 && !in.empty(); ++tick) {
      const uint8_t op = in.u8() % 3;
      std::array<jump::can::MotorCommand, jump::kNumJoints> commands;
      for (auto& c : commands) {
        c.p_des = in.get<float>();
        c.v_des = in.get<float>();
        c.kp = in.get<float>();
        c.kd = in.get<float>();
        c.t_ff = in.get<float>();
      }
      std::vector<Frame> before, replies;
      const int count = in.u8() % 32;
      for (int i = 0; i < count && !in.empty(); ++i) {
        Frame fr;
        fr.flags = in.u8();
        fr.bus = in.u8() % jump::kNumLegs;
        fr.f.can_id = in.get<uint32_t>();
        fr.f.len = in.u8();
        for (int k = 0; k < 8; ++k) fr.f.data[k] = in.u8();
        (fr.flags & 1 ? replies : before).push_back(fr);
      }
      for (const Frame& fr : before) writeFrame(peers[fr.bus], fr);
      if (op == 2) {
        bm.poll();
        continue;
      }
      std::thread motors(playMotors, peers, replies);
      if (op == 0) (void)bm.exchange(commands);
      else (void)bm.sendSpecialToAll(jump::can::SpecialFrame::kEnterMotorMode);
      motors.join();
    }
    (void)bm.motorsOk();
    (void)bm.problems();
    for (int m = 0; m < jump::kNumJoints; ++m) (void)bm.link(m);
  }
  for (int fd : peers) ::close(fd);
  return 0;
}
