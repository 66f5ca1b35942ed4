// The controller's LCM command path as jump_ctrl runs it: raw bytes published on the fsm_command and
// jump_command channels of an in-process LCM (memq://), decoded by liblcm's generated code and handled by
// ControllerProcess (command policy / MAC verifier, arming, taskFromCommand, JumpController requests) between
// ticks of the controller on the test back end. A fresh process per input (deterministic). Input:
//   byte 0: bit 0 policy (0 insecure: every command reaches the controller; 1 authenticated with a fixed key)
//   then messages: ctl (1 byte: bit 0 channel fsm/jump, bit 1 sign it with the key when it decodes,
//   bit 2 set its timestamp to now first, bits 4-5 controller ticks after it, less one) | length (1) | bytes.
#include <lcm/lcm-cpp.hpp>

#include <cstddef>
#include <cstdint>
#include <vector>

#include "jump_ctrl/command_auth.h"
#include "jump_ctrl/controller_process.h"
#include "fuzz_support.h"
#include "jump_fsm/synthetic_jump.h"
#include "jump_fsm/test_bridge.h"

namespace {
using namespace jump;
using namespace jump::fsm;

struct Shared {
  RobotModel model = loadRobotModel(defaultRobotConfigPath());
  TrajectoryLibrary library = makeSyntheticLibrary(model);
  ControllerConfig controller = [] {
    ControllerConfig c = loadControllerConfig(defaultControllerConfigPath());
    c.allow_uncertified = true;  // the synthetic hops are never certified
    return c;
  }();
  ProcessConfig process = [] {
    ProcessConfig c = loadProcessConfig(defaultProcessConfigPath());
    c.realtime = false;
    return c;
  }();
  auth::Key key = [] {
    auth::Key k;
    for (size_t i = 0; i < k.size(); ++i) k[i] = static_cast<uint8_t>(0x5a ^ i);
    return k;
  }();
};

// Re-encodes `raw` signed with `key` (and stamped now) when it decodes as T; else returns it unchanged.
template <typename T>
std::vector<uint8_t> maybeSign(const std::string& raw, bool sign, bool stamp, const auth::Key& key) {
  std::vector<uint8_t> out(raw.begin(), raw.end());
  if (!sign && !stamp) return out;
  T m;
  if (m.decode(raw.data(), 0, static_cast<int>(raw.size())) < 0) return out;
  if (stamp) m.timestamp_us = wallMicros();
  if (sign) auth::sign(key, &m);
  out.resize(static_cast<size_t>(m.getEncodedSize()));
  if (m.encode(out.data(), 0, static_cast<int>(out.size())) < 0) out.assign(raw.begin(), raw.end());
  return out;
}
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static Shared s;
  static lcm::LCM lcm("memq://");
  if (size == 0) return 0;
  jump::fuzz::Bytes in(data, size);
  const bool authenticated = in.u8() & 1;
  const CommandPolicy policy = authenticated ? CommandPolicy::authenticated(s.key, 0.5) : CommandPolicy::insecure();
  TestRobotBridge bridge(s.model);
  JumpController ctrl(s.model, s.controller, &s.library);
  {
    ControllerProcess process(lcm, bridge, ctrl, s.process, policy);
    for (int i = 0; i < 16 && !in.empty(); ++i) {
      const uint8_t ctl = in.u8();
      const std::string raw = in.take(in.u8());
      const bool fsm = !(ctl & 1);
      const std::vector<uint8_t> bytes =
          fsm ? maybeSign<fsm_command_lcmt>(raw, ctl & 2, ctl & 4, s.key)
              : maybeSign<jump_command_lcmt>(raw, ctl & 2, ctl & 4, s.key);
      lcm.publish(fsm ? s.process.channels.fsm_command : s.process.channels.jump_command, bytes.data(),
                  static_cast<unsigned int>(bytes.size()));
      for (int t = 0; t <= ((ctl >> 4) & 3); ++t) process.step();
    }
    // Anything still queued is handled by this process, not the next input's.
    for (int t = 0; t < 4; ++t) process.step();
  }
  // The process's own publications (status, leg data) are dropped with no subscriber left: the queue of the
  // shared memq:// instance stays empty between inputs.
  while (lcm.handleTimeout(0) > 0) {
  }
  return 0;
}
