// Authenticated commands (docs/security.md): the MAC over the canonical encoding, the timestamp window, the
// replay filter, key files; then the controller process under each command policy, with arming, over memq://.
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <lcm/lcm-cpp.hpp>

#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iterator>
#include <functional>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "jump_ctrl/command_auth.h"
#include "jump_ctrl/controller_process.h"
#include "jump_fsm/synthetic_jump.h"
#include "jump_fsm/test_bridge.h"

namespace jump::fsm {
namespace {

using auth::CommandVerifier;
using auth::Key;
using auth::Verdict;

constexpr int64_t kNow = 1'800'000'000'000'000;  // us, any wall-clock time
constexpr double kWindow = 0.5;                   // s

Key testKey(uint8_t base = 1) {
  Key k;
  for (size_t i = 0; i < k.size(); ++i) k[i] = static_cast<uint8_t>(base + i);
  return k;
}

fsm_command_lcmt fsmCommand(int32_t seq, int32_t mode, int64_t ts = kNow) {
  fsm_command_lcmt m{};
  m.timestamp_us = ts;
  m.sequence = seq;
  m.control_mode = mode;
  return m;
}

jump_command_lcmt jumpCommand(int32_t seq, int64_t ts = kNow) {
  JumpTask t = defaultTask(JumpFamily::kBackFlip);
  t.addObstacle(Obstacle{Obstacle::Kind::kGround, 0.1, 0.2, 0.05});
  return commandFromTask(t, seq, ts);
}

template <class M>
M signedWith(M m, const Key& k = testKey()) {
  auth::sign(k, &m);
  return m;
}

// Every field of a message as (address, size), the mac excluded.
std::vector<std::pair<void*, size_t>> fields(fsm_command_lcmt* m) {
  return {{&m->timestamp_us, 8}, {&m->sequence, 4}, {&m->control_mode, 4}, {&m->arm_duration, 8}};
}
std::vector<std::pair<void*, size_t>> fields(jump_command_lcmt* m) {
  std::vector<std::pair<void*, size_t>> f = {{&m->timestamp_us, 8}, {&m->sequence, 4}, {&m->family, 4},
                                             {&m->landing_surface_start, 8}, {&m->num_obstacles, 4}};
  for (int i = 0; i < 3; ++i) f.push_back({&m->target_position[i], 8}), f.push_back({&m->target_rpy[i], 8});
  for (int i = 0; i < 4; ++i) {
    f.push_back({&m->obstacle_kind[i], 4});
    f.push_back({&m->obstacle_start[i], 8});
    f.push_back({&m->obstacle_end[i], 8});
    f.push_back({&m->obstacle_height[i], 8});
  }
  return f;
}

// Flips every bit of every field (and of the mac) of a signed message in turn: each copy must fail the MAC.
template <class M, class Check>
void expectEveryBitFlipRejected(const M& good, Check check) {
  int flips = 0;
  M probe = good;
  for (auto [p, n] : fields(&probe)) {
    const size_t offset = static_cast<uint8_t*>(p) - reinterpret_cast<uint8_t*>(&probe);
    for (size_t bit = 0; bit < 8 * n; ++bit) {
      M m = good;
      reinterpret_cast<uint8_t*>(&m)[offset + bit / 8] ^= static_cast<uint8_t>(1u << (bit % 8));
      ASSERT_EQ(check(m), Verdict::kBadMac) << "field at byte " << offset << ", bit " << bit;
      ++flips;
    }
  }
  for (size_t bit = 0; bit < 8 * auth::kMacBytes; ++bit) {
    M m = good;
    m.mac[bit / 8] ^= static_cast<uint8_t>(1u << (bit % 8));
    ASSERT_EQ(check(m), Verdict::kBadMac) << "mac bit " << bit;
    ++flips;
  }
  EXPECT_GT(flips, 256);
}

TEST(CommandAuth, GoodMacsAreAccepted) {
  CommandVerifier v(testKey(), kWindow);
  EXPECT_EQ(v.check(signedWith(fsmCommand(1, 1)), kNow, false), Verdict::kAccepted);
  EXPECT_EQ(v.check(signedWith(jumpCommand(1)), kNow), Verdict::kAccepted);
}

TEST(CommandAuth, OneFlippedBitInAnyFieldOrInTheMacIsRefused) {
  CommandVerifier v(testKey(), kWindow);
  fsm_command_lcmt f = fsmCommand(5, kArmCommand);
  f.arm_duration = 10;
  expectEveryBitFlipRejected(signedWith(f), [&](const fsm_command_lcmt& m) { return v.check(m, kNow, false); });
  expectEveryBitFlipRejected(signedWith(jumpCommand(5)), [&](const jump_command_lcmt& m) { return v.check(m, kNow); });
  // Nothing forged touched the replay state: the genuine messages still pass.
  EXPECT_EQ(v.check(signedWith(f), kNow, false), Verdict::kAccepted);
  EXPECT_EQ(v.check(signedWith(jumpCommand(5)), kNow), Verdict::kAccepted);
}

TEST(CommandAuth, MissingMacAndWrongKeyHaveTheirOwnReasons) {
  CommandVerifier v(testKey(), kWindow);
  EXPECT_EQ(v.check(fsmCommand(1, 99), kNow, true), Verdict::kMissingMac);
  EXPECT_EQ(v.check(jumpCommand(1), kNow), Verdict::kMissingMac);
  EXPECT_EQ(v.check(signedWith(fsmCommand(1, 99), testKey(7)), kNow, true), Verdict::kBadMac);
  EXPECT_EQ(v.check(signedWith(jumpCommand(1), testKey(7)), kNow), Verdict::kBadMac);
  EXPECT_STREQ(auth::verdictName(Verdict::kMissingMac), "missing MAC");
  EXPECT_STREQ(auth::verdictName(Verdict::kBadMac), "bad MAC");
  EXPECT_STREQ(auth::verdictName(Verdict::kStaleTimestamp), "timestamp outside window");
  EXPECT_STREQ(auth::verdictName(Verdict::kReplayed), "replayed");
}

TEST(CommandAuth, TimestampsOutsideTheWindowAreRefusedBothWays) {
  CommandVerifier v(testKey(), kWindow);
  const int64_t w = 500'000;
  EXPECT_EQ(v.check(signedWith(fsmCommand(1, 1, kNow - w - 1)), kNow, false), Verdict::kStaleTimestamp);
  EXPECT_EQ(v.check(signedWith(fsmCommand(2, 1, kNow + w + 1)), kNow, false), Verdict::kStaleTimestamp);
  EXPECT_EQ(v.check(signedWith(jumpCommand(1, kNow - 10 * w)), kNow), Verdict::kStaleTimestamp);
  EXPECT_EQ(v.check(signedWith(jumpCommand(2, std::numeric_limits<int64_t>::min())), kNow), Verdict::kStaleTimestamp);
  EXPECT_EQ(v.check(signedWith(jumpCommand(3, std::numeric_limits<int64_t>::max())), kNow), Verdict::kStaleTimestamp);
  // A stale message does not consume its sequence number.
  EXPECT_EQ(v.check(signedWith(fsmCommand(1, 1, kNow - w)), kNow, false), Verdict::kAccepted);
  EXPECT_EQ(v.check(signedWith(jumpCommand(1, kNow + w)), kNow), Verdict::kAccepted);
}

TEST(CommandAuth, ReplayedAndNonIncreasingSequencesAreRefused) {
  CommandVerifier v(testKey(), kWindow);
  const fsm_command_lcmt stand = signedWith(fsmCommand(10, 1));
  EXPECT_EQ(v.check(stand, kNow, false), Verdict::kAccepted);
  EXPECT_EQ(v.check(stand, kNow + 1000, false), Verdict::kReplayed);
  EXPECT_EQ(v.check(signedWith(fsmCommand(9, 3, kNow + 1)), kNow, false), Verdict::kReplayed);
  const jump_command_lcmt jump = signedWith(jumpCommand(4));
  EXPECT_EQ(v.check(jump, kNow), Verdict::kAccepted);
  EXPECT_EQ(v.check(jump, kNow), Verdict::kReplayed);
  EXPECT_EQ(v.check(signedWith(jumpCommand(3, kNow + 1)), kNow), Verdict::kReplayed);
  // The channels keep their own sequences.
  EXPECT_EQ(v.check(signedWith(jumpCommand(5)), kNow), Verdict::kAccepted);
  EXPECT_EQ(v.check(signedWith(fsmCommand(11, 3)), kNow, false), Verdict::kAccepted);
}

TEST(CommandAuth, StopsMayRestartTheirSequenceButNotBeReplayed) {
  CommandVerifier v(testKey(), kWindow);
  EXPECT_EQ(v.check(signedWith(fsmCommand(std::numeric_limits<int32_t>::max(), 1)), kNow, false), Verdict::kAccepted);
  const fsm_command_lcmt stop = signedWith(fsmCommand(0, 99, kNow + 10));
  EXPECT_EQ(v.check(stop, kNow, true), Verdict::kAccepted) << "a restarted client stops the robot";
  EXPECT_EQ(v.check(stop, kNow, true), Verdict::kReplayed) << "the same stop twice";
  EXPECT_EQ(v.check(signedWith(fsmCommand(0, 0, kNow + 5)), kNow, true), Verdict::kReplayed) << "an older stop";
  EXPECT_EQ(v.check(signedWith(fsmCommand(0, 0, kNow + 11)), kNow, true), Verdict::kAccepted);
  EXPECT_EQ(v.check(signedWith(fsmCommand(1, 1, kNow + 12)), kNow, false), Verdict::kReplayed) << "not a stop";
}

// The canonical encoding as docs/security.md defines it, byte for byte, and one MAC computed elsewhere
// (Python's hmac module over the same bytes, scripts/jump_cmd.py): C++ and Python clients sign alike.
TEST(CommandAuth, CanonicalEncodingMatchesTheDocumentedLayout) {
  fsm_command_lcmt f = fsmCommand(0x01020304, 100, 0x0102030405060708);
  f.arm_duration = 1.0;
  const auth::Canonical c = auth::canonicalBytes(f);
  const std::string tag = "fsm_command_lcmt/v1";
  ASSERT_EQ(c.size, tag.size() + 1 + 8 + 4 + 4 + 8);
  EXPECT_EQ(std::string(reinterpret_cast<const char*>(c.bytes.data()), tag.size()), tag);
  const std::vector<uint8_t> rest(c.bytes.begin() + tag.size(), c.bytes.begin() + c.size);
  const std::vector<uint8_t> want = {0, 1, 2, 3, 4, 5, 6, 7, 8, 1, 2, 3, 4, 0, 0, 0, 100,
                                     0x3f, 0xf0, 0, 0, 0, 0, 0, 0};
  EXPECT_EQ(rest, want);
  EXPECT_EQ(auth::canonicalBytes(jumpCommand(1)).size, std::string("jump_command_lcmt/v2").size() + 1 + 192);
}

TEST(CommandAuth, MacMatchesPythonHmac) {
  fsm_command_lcmt f = fsmCommand(7, 100, 1'700'000'000'123'456);
  f.arm_duration = 12.5;
  const auth::Mac mac = auth::computeMac(testKey(), auth::canonicalBytes(f));
  std::string hex;
  for (uint8_t b : mac) {
    char h[3];
    std::snprintf(h, sizeof h, "%02x", b);
    hex += h;
  }
  // python3 -c 'import hmac,hashlib,struct; k=bytes(range(1,33));
  //   print(hmac.new(k, b"fsm_command_lcmt/v1\0"+struct.pack(">qiid",1700000000123456,7,100,12.5),
  //   hashlib.sha256).hexdigest())'
  EXPECT_EQ(hex, "8118f5437eebbf4031bda1eadf13069db684b8d5feb213b204e00897aafadc01");
}

class KeyFile : public ::testing::Test {
 protected:
  void SetUp() override {
    char tmpl[] = "/tmp/jump_key_XXXXXX";
    ASSERT_NE(::mkdtemp(tmpl), nullptr);
    dir = tmpl;
  }
  void TearDown() override { std::system(("rm -rf " + dir).c_str()); }
  std::string write(const std::string& name, const std::string& text, mode_t mode) {
    const std::string p = dir + "/" + name;
    std::ofstream(p) << text;
    ::chmod(p.c_str(), mode);
    return p;
  }
  static std::string problem(const std::string& path) {
    try {
      auth::loadKeyFile(path);
    } catch (const std::exception& e) {
      return e.what();
    }
    return "";
  }
  std::string dir;
};

TEST_F(KeyFile, KeygenWritesAnOwnerOnlyKeyThatLoads) {
  const std::string p = dir + "/key";
  auth::writeNewKeyFile(p);
  struct stat st {};
  ASSERT_EQ(::stat(p.c_str(), &st), 0);
  EXPECT_EQ(st.st_mode & 0777, 0600u);
  EXPECT_EQ(st.st_size, 65);
  EXPECT_EQ(problem(p), "");
  EXPECT_THROW(auth::writeNewKeyFile(p), std::runtime_error) << "an existing key is never overwritten";
  const std::string q = dir + "/key2";
  auth::writeNewKeyFile(q);
  EXPECT_NE(auth::loadKeyFile(p), auth::loadKeyFile(q));
}

TEST_F(KeyFile, GroupOrOtherPermissionsAreRefused) {
  const std::string hex(64, 'a');
  EXPECT_EQ(problem(write("ok", hex + "\n", 0600)), "");
  EXPECT_EQ(problem(write("ro", hex, 0400)), "");
  for (mode_t m : {0640, 0620, 0610, 0604, 0602, 0601, 0644, 0666}) {
    const std::string why = problem(write("k" + std::to_string(m), hex, m));
    EXPECT_NE(why.find("group or others"), std::string::npos) << std::oct << m << ": " << why;
  }
}

TEST_F(KeyFile, WrongSizeFormatOrTypeIsRefused) {
  EXPECT_NE(problem(write("short", std::string(63, 'a'), 0600)).find("64 hex"), std::string::npos);
  EXPECT_NE(problem(write("long", std::string(66, 'a'), 0600)).find("64 hex"), std::string::npos);
  EXPECT_NE(problem(write("two_newlines", std::string(64, 'a') + "\n\n", 0600)).find("64 hex"), std::string::npos);
  EXPECT_NE(problem(write("empty", "", 0600)).find("64 hex"), std::string::npos);
  EXPECT_NE(problem(write("nothex", std::string(63, 'a') + "g", 0600)).find("not hex"), std::string::npos);
  EXPECT_NE(problem(dir + "/missing").find("No such file"), std::string::npos);
  EXPECT_NE(problem(dir).find("not a regular file"), std::string::npos);
}

TEST_F(KeyFile, ProcessConfigResolvesTheKeyPathAndRefusesUnknownKeys) {
  std::ifstream in(defaultProcessConfigPath());
  const std::string shipped((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_EQ(loadProcessConfig(defaultProcessConfigPath()).command_auth.key_file, "") << "shipped without a key";
  auto withAuth = [&](const std::string& block) {
    const size_t at = shipped.find("command_auth:");
    return write("jump_ctrl.yaml", shipped.substr(0, at) + block, 0600);
  };
  const ProcessConfig c = loadProcessConfig(withAuth("command_auth:\n  key_file: keys/robot.key\n  timestamp_window: 0.25\n"));
  EXPECT_EQ(c.command_auth.key_file, dir + "/keys/robot.key") << "relative to the config's folder";
  EXPECT_EQ(c.command_auth.timestamp_window, 0.25);
  EXPECT_EQ(loadProcessConfig(withAuth("command_auth:\n  key_file: /etc/k\n  timestamp_window: 0.5\n")).command_auth.key_file,
            "/etc/k");
  auto refusal = [&](const std::string& block) {
    try {
      loadProcessConfig(withAuth(block));
    } catch (const std::exception& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_NE(refusal("command_auth:\n  key_file: \"\"\n  timestamp_window: 0.5\n  keyfile: x\n").find("unknown key command_auth.keyfile"),
            std::string::npos);
  EXPECT_NE(refusal("command_auth:\n  key_file: \"\"\n  timestamp_window: 0\n").find("timestamp_window"), std::string::npos);
  EXPECT_NE(refusal("command_auth:\n  key_file: \"\"\n  timestamp_window: 0.5\nrealtim: true\n").find("unknown key realtim"),
            std::string::npos);
  EXPECT_NE(refusal("").find("missing section 'command_auth'"), std::string::npos);
}

// A fuzz_config_process finding (UBSan): a count of -.inf or 1e300 must be refused by the range check before
// any conversion to int (converting it is undefined behaviour).
TEST_F(KeyFile, ProcessConfigCountsOutOfRangeAreRefusedWithoutConversion) {
  std::ifstream in(defaultProcessConfigPath());
  const std::string shipped((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  for (const char* value : {"-.inf", ".inf", "1e300", "-1e300", ".nan", "0"}) {
    for (const char* key : {"max_messages_per_tick:", "subscription_queue_capacity:"}) {
      std::string text = shipped;
      const size_t at = text.find(key);
      ASSERT_NE(at, std::string::npos);
      const size_t end = text.find('#', at);
      text.replace(at, end - at, std::string(key) + " " + value + "  ");
      try {
        loadProcessConfig(write("counts.yaml", text, 0600));
        ADD_FAILURE() << key << " " << value << " accepted";
      } catch (const std::exception& e) {
        const std::string what = e.what();
        EXPECT_TRUE(what.find(std::string(key, std::strlen(key) - 1) + " = " + value) != std::string::npos ||
                    what.find(std::string(key, std::strlen(key) - 1) + " is not an integer") != std::string::npos)
            << what;
      }
    }
  }
}

// --- the controller process under each policy --------------------------------------------------------------

const RobotModel& robot() {
  static const RobotModel m = loadRobotModel(defaultRobotConfigPath());
  return m;
}

class CommandPolicyProcess : public ::testing::Test {
 protected:
  CommandPolicyProcess() : lcm("memq://"), library(makeSyntheticLibrary(robot())), bridge(robot()), ctrl(robot(), cfg(), &library) {
    config = loadProcessConfig(defaultProcessConfigPath());
    config.realtime = false;
  }
  static ControllerConfig cfg() {
    ControllerConfig c = loadControllerConfig(defaultControllerConfigPath());
    c.allow_uncertified = true;
    return c;
  }
  void start(const CommandPolicy& p) { process.emplace(lcm, bridge, ctrl, config, p); }
  void steps(int n) {
    for (int i = 0; i < n; ++i) process->step();
  }
  // Sends, handles, returns the response the process recorded.
  std::string mode(int32_t mode, int32_t seq, bool sign = true, double arm = 0, int64_t age_us = 0) {
    fsm_command_lcmt m = fsmCommand(seq, mode, wallMicros() - age_us);
    m.arm_duration = arm;
    if (sign) auth::sign(testKey(), &m);
    lcm.publish(config.channels.fsm_command, &m);
    steps(1);
    return process->processStatus().fsm_command_response;
  }
  void jump(int32_t seq, bool sign = true) {
    JumpTask t = defaultTask(JumpFamily::kFrontJump);
    t.distance = 0.2;
    jump_command_lcmt m = commandFromTask(t, seq, wallMicros());
    if (sign) auth::sign(testKey(), &m);
    lcm.publish(config.channels.jump_command, &m);
    steps(1);
  }
  void standUp(bool sign) {
    ASSERT_EQ(mode(1, 1, sign), "");
    steps(1700);
    ASSERT_EQ(ctrl.status().state, FsmStateName::kBalanceStand);
  }
  lcm::LCM lcm;
  TrajectoryLibrary library;
  TestRobotBridge bridge;
  JumpController ctrl;
  ProcessConfig config;
  std::optional<ControllerProcess> process;
};

TEST_F(CommandPolicyProcess, WithoutAKeyOnlyDampingIsAccepted) {
  start(CommandPolicy{});
  EXPECT_EQ(process->processStatus().command_auth, "no key");
  EXPECT_NE(mode(1, 1, false).find("no key"), std::string::npos);
  EXPECT_NE(mode(kArmCommand, 2, false, 10).find("no key"), std::string::npos);
  jump(1, false);
  EXPECT_NE(process->processStatus().auth_refusal.find("no jump is accepted"), std::string::npos);
  EXPECT_EQ(ctrl.status().last_sequence_seen, 0u) << "refused before the controller's bookkeeping";
  EXPECT_EQ(ctrl.status().state, FsmStateName::kPassive);
  EXPECT_EQ(process->processStatus().auth_refused, 3);
  EXPECT_EQ(mode(99, 3, false), "");
  EXPECT_EQ(ctrl.status().state, FsmStateName::kDamping);
}

TEST_F(CommandPolicyProcess, KeyedProcessRefusesForgeriesWithTheirReasonAndKeepsSequencesIntact) {
  start(CommandPolicy::authenticated(testKey(), kWindow));
  EXPECT_NE(mode(1, std::numeric_limits<int32_t>::max(), false).find("missing MAC"), std::string::npos);
  fsm_command_lcmt forged = fsmCommand(std::numeric_limits<int32_t>::max(), 1, wallMicros());
  auth::sign(testKey(9), &forged);
  lcm.publish(config.channels.fsm_command, &forged);
  steps(1);
  EXPECT_NE(process->processStatus().fsm_command_response.find("bad MAC"), std::string::npos);
  EXPECT_NE(mode(1, 1, true, 0, 2'000'000).find("timestamp outside window"), std::string::npos);
  EXPECT_EQ(process->processStatus().fsm_command_sequence, 0) << "forgeries must not consume sequence numbers";
  standUp(true);
  EXPECT_NE(mode(3, 1).find("replayed"), std::string::npos);
  EXPECT_EQ(process->processStatus().auth_refused, 4);
  EXPECT_EQ(process->processStatus().auth_refusal.find("fsm_command sequence 1: replayed"), 0u)
      << process->processStatus().auth_refusal;
}

TEST_F(CommandPolicyProcess, SignedArmThenJumpAndEveryWayTheArmEnds) {
  start(CommandPolicy::authenticated(testKey(), kWindow));
  EXPECT_NE(mode(kArmCommand, 1, true, 5).find("arm refused in PASSIVE"), std::string::npos);
  ASSERT_EQ(mode(1, 2), "");
  steps(1700);
  ASSERT_EQ(ctrl.status().state, FsmStateName::kBalanceStand);
  jump(1);
  EXPECT_NE(ctrl.status().last_refusal.find("not armed"), std::string::npos) << ctrl.status().last_refusal;
  EXPECT_NE(mode(kArmCommand, 3, true, 30.001).find("outside (0, 30"), std::string::npos);
  EXPECT_NE(mode(kArmCommand, 4, true, 0).find("outside (0, 30"), std::string::npos);
  EXPECT_FALSE(process->arming().armed());
  ASSERT_EQ(mode(kArmCommand, 5, true, 30), "");
  EXPECT_TRUE(process->processStatus().armed);
  EXPECT_NEAR(process->processStatus().arm_remaining, 30, 0.01);
  jump(2);
  EXPECT_EQ(ctrl.status().requests_accepted, 1u) << ctrl.status().last_refusal;
  steps(2000);
  ASSERT_EQ(ctrl.status().jumps_completed, 1u) << ctrl.status().fault;
  EXPECT_FALSE(process->arming().armed());
  EXPECT_EQ(process->arming().disarmReason(), "jump completed");
  jump(3);
  EXPECT_NE(ctrl.status().last_refusal.find("not armed"), std::string::npos) << "one arm, one jump";

  ASSERT_EQ(mode(kArmCommand, 6, true, 0.2), "");
  steps(static_cast<int>(0.25 / ctrl.dt()));
  EXPECT_FALSE(process->arming().armed());
  EXPECT_EQ(process->arming().disarmReason(), "arm expired");

  ASSERT_EQ(mode(kArmCommand, 7, true, 10), "");
  ASSERT_EQ(mode(kDisarmCommand, 8), "");
  EXPECT_EQ(process->arming().disarmReason(), "disarm command");

  ASSERT_EQ(mode(kArmCommand, 9, true, 10), "");
  ASSERT_EQ(mode(99, 0), "") << "a signed stop with a restarted sequence";
  EXPECT_EQ(ctrl.status().state, FsmStateName::kDamping);
  EXPECT_FALSE(process->arming().armed());
  EXPECT_NE(process->arming().disarmReason().find("stop command"), std::string::npos);
  EXPECT_EQ(process->processStatus().auth_refused, 0);
}

TEST_F(CommandPolicyProcess, AFaultDisarms) {
  start(CommandPolicy::insecure());
  EXPECT_EQ(process->processStatus().command_auth, "insecure");
  ASSERT_EQ(mode(1, 1, false), "");
  steps(1700);
  ASSERT_EQ(mode(kArmCommand, 2, false, 10), "") << "insecure: unsigned, but an arm is still needed";
  ASSERT_TRUE(process->arming().armed());
  bridge.setReadFails(true);  // a sensor fault: the controller goes to damping on its own
  steps(2);
  EXPECT_EQ(ctrl.status().state, FsmStateName::kDamping);
  EXPECT_FALSE(process->arming().armed());
  EXPECT_EQ(process->arming().disarmReason(), "fault or e-stop");
}

}  // namespace
}  // namespace jump::fsm
