// jump_can_tool: speaks the MIT motor protocol on one CAN interface, for bench work and as the driver side in
// the can-utils peer tests (docs/can-wiring.md "Tools").
//   jump_can_tool send    --interface can0 --id 2 --p 1.0 --v 0 --kp 20 --kd 0.5 --tau 0   (encode + send)
//   jump_can_tool special --interface can0 --id 2 --frame enter|exit|zero
//   jump_can_tool listen  --interface can0 --count 3 --timeout 2   (decode every frame seen, one line each)
// Ranges come from --model (a key of motor_models in --can-config).
// Exit status (README "Command line"): 0 ok, 1 a runtime failure (no such interface, timeout), 2 bad usage.
#include <CLI/CLI.hpp>

#include <chrono>
#include <cstdio>
#include <iostream>

#include <linux/can/error.h>

#include "jump_can/can_bridge.h"
#include "jump_can/can_config.h"
#include "jump_can/can_socket.h"
#include "jump_can/motor_codec.h"
#include "jump_cli/cli.h"

using namespace jump::can;

namespace {

std::string hexBytes(const uint8_t* d, int n) {
  std::string s;
  char b[4];
  for (int i = 0; i < n; ++i) {
    std::snprintf(b, sizeof(b), "%02X", d[i]);
    s += b;
  }
  return s;
}

void printFrame(const struct can_frame& f, const MotorRanges& r, uint32_t master_id) {
  const uint32_t id = f.can_id & CAN_SFF_MASK;
  std::printf("frame id=0x%03X dlc=%d data=%s ", id, f.can_dlc, hexBytes(f.data, f.can_dlc).c_str());
  if (f.can_id & CAN_ERR_FLAG) {
    std::printf("error %s\n", decodeErrorFrame(f).description.c_str());
  } else if (id == master_id) {
    MotorReply reply;
    if (decodeReply(f.data, f.can_dlc, r, &reply) != DecodeError::kNone) {
      std::printf("refused wrong_length\n");
    } else {
      std::printf("reply motor=%d p=%.6f v=%.6f t=%.6f", reply.motor_id, reply.position, reply.velocity,
                  reply.torque);
      if (reply.bus_voltage) std::printf(" vbus=%.1f", *reply.bus_voltage);
      std::printf("\n");
    }
  } else if (f.can_dlc == kCommandLength) {
    CommandPayload p;
    std::copy(f.data, f.data + kCommandLength, p.begin());
    if (const auto s = asSpecialFrame(p)) {
      std::printf("special motor=%u %s\n", id, specialFrameName(*s));
    } else {
      const MotorCommand c = decodeCommand(p, r);
      std::printf("command motor=%u p=%.6f v=%.6f kp=%.6f kd=%.6f t=%.6f\n", id, c.p_des, c.v_des, c.kp, c.kd,
                  c.t_ff);
    }
  } else {
    std::printf("refused wrong_length\n");
  }
  std::fflush(stdout);
}

void sendCommand(const std::string& interface, uint32_t id, const MotorCommand& c, const MotorRanges& ranges) {
  CanSocket socket(interface, CanSocketOptions{});
  int clamped = 0;
  const CommandPayload p = encodeCommand(c, ranges, &clamped);
  if (!socket.send(id, p.data(), kCommandLength)) throw CanError("transmit queue full");
  std::printf("sent id=0x%03X data=%s clamped_fields=%d\n", id, hexBytes(p.data(), kCommandLength).c_str(), clamped);
}

void sendSpecial(const std::string& interface, uint32_t id, const std::string& which) {
  CanSocket socket(interface, CanSocketOptions{});
  const SpecialFrame s = which == "enter" ? SpecialFrame::kEnterMotorMode
                         : which == "exit" ? SpecialFrame::kExitMotorMode
                                           : SpecialFrame::kSetZero;
  const CommandPayload p = specialFramePayload(s);
  if (!socket.send(id, p.data(), kCommandLength)) throw CanError("transmit queue full");
  std::printf("sent id=0x%03X data=%s\n", id, hexBytes(p.data(), kCommandLength).c_str());
}

// Prints `count` frames; exit code 1 when they do not arrive within timeout_s.
int listenFrames(const std::string& interface, int count, double timeout_s, const MotorRanges& ranges,
                 uint32_t master_id) {
  CanSocket socket(interface, CanSocketOptions{});
  const auto end = std::chrono::steady_clock::now() + std::chrono::duration_cast<std::chrono::nanoseconds>(
                                                          std::chrono::duration<double>(timeout_s));
  int seen = 0;
  // Ready marker for scripts that start a listener before sending.
  std::printf("listening on %s\n", interface.c_str());
  std::fflush(stdout);
  while (seen < count) {
    const auto now = std::chrono::steady_clock::now();
    if (now >= end) {
      std::fprintf(stderr, "jump_can_tool: timeout after %d of %d frames\n", seen, count);
      return jump::cli::kExitFailure;
    }
    if (!socket.waitReadable(end - now)) continue;
    struct can_frame f;
    while (seen < count && socket.receive(&f)) {
      printFrame(f, ranges, master_id);
      ++seen;
    }
  }
  return jump::cli::kExitOk;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"MIT motor protocol on one CAN interface", "jump_can_tool"};
  app.require_subcommand(1);
  app.fallthrough();  // --can-config and --model after the sub-command too
  std::string interface = "can0", config_path = defaultCanConfigPath(), model = "mini_cheetah";
  app.add_option("--can-config", config_path, "robot-interface YAML (motor_models; default config/robot_interface/)");
  app.add_option("--model", model, "motor model whose ranges encode/decode values");
  jump::cli::addRenamedOption(app, "--config", "--can-config");

  auto* send = app.add_subcommand("send", "encode and send one command frame");
  uint32_t id = 1;
  MotorCommand c;
  send->add_option("--interface", interface)->required();
  send->add_option("--id", id, "motor CAN id")->required();
  send->add_option("--p", c.p_des, "rad");
  send->add_option("--v", c.v_des, "rad/s");
  send->add_option("--kp", c.kp, "Nm/rad");
  send->add_option("--kd", c.kd, "Nm s/rad");
  send->add_option("--tau", c.t_ff, "Nm");

  auto* special = app.add_subcommand("special", "send enter / exit motor mode or set zero");
  std::string which = "enter";
  special->add_option("--interface", interface)->required();
  special->add_option("--id", id, "motor CAN id")->required();
  special->add_option("--frame", which, "enter, exit or zero")->check(jump::cli::oneOf({"enter", "exit", "zero"}, "frame"));

  auto* listen = app.add_subcommand("listen", "print every frame decoded, one line each");
  int count = 1;
  double timeout_s = 2.0;
  listen->add_option("--interface", interface)->required();
  listen->add_option("--count", count, "frames to print before exiting")->check(jump::cli::positive());
  listen->add_option("--timeout", timeout_s, "give up after this many seconds (exit code 1)")->check(jump::cli::positive());
  jump::cli::addRenamedOption(*listen, "--timeout-s", "--timeout");
  if (const int rc = jump::cli::parse(app, argc, argv); rc >= 0) return rc;

  try {
    const CanConfig config = loadCanConfig(config_path);
    const auto it = config.motor_models.find(model);
    if (it == config.motor_models.end()) throw jump::ConfigError("unknown motor model '" + model + "'");
    const MotorRanges& ranges = it->second;
    if (*send) sendCommand(interface, id, c, ranges);
    else if (*special) sendSpecial(interface, id, which);
    else if (*listen) return listenFrames(interface, count, timeout_s, ranges, config.master_id);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "jump_can_tool: %s\n", e.what());
    return jump::cli::kExitFailure;
  }
  return jump::cli::kExitOk;
}
