// The controller process in-process over memq://: commands in, status out, bounded handling per tick, a
// flood that cannot grow memory or stall the loop, and the message conversions.
#include <gtest/gtest.h>

#include <lcm/lcm-cpp.hpp>

#include <cmath>
#include <limits>

#include "jump_ctrl/controller_process.h"
#include "jump_fsm/synthetic_jump.h"
#include "jump_fsm/test_bridge.h"
#include "process_test_support.h"

namespace jump::fsm {
namespace {

const RobotModel& robot() {
  static const RobotModel m = loadRobotModel(defaultRobotConfigPath());
  return m;
}

struct StatusSink {
  void on(const lcm::ReceiveBuffer*, const std::string&, const jump_status_lcmt* m) {
    last = *m;
    ++count;
  }
  jump_status_lcmt last;
  int count = 0;
};

class LcmProcess : public ::testing::Test {
 protected:
  LcmProcess()
      : lcm("memq://"),
        library(makeSyntheticLibrary(robot())),
        bridge(robot()),
        ctrl(robot(), controllerConfig(), &library),
        config(testConfig()),
        process(lcm, bridge, ctrl, config, CommandPolicy::insecure()) {
    lcm.subscribe(config.channels.jump_status, &StatusSink::on, &sink);
  }
  static ControllerConfig controllerConfig() { return testing::uncertifiedControllerConfig(); }
  static ProcessConfig testConfig() { return testing::unpacedProcessConfig(); }
  void steps(int n) {
    for (int i = 0; i < n; ++i) process.step();
  }
  void sendMode(int mode, int seq) {
    fsm_command_lcmt m{};
    m.timestamp_us = 0;
    m.sequence = seq;
    m.control_mode = mode;
    lcm.publish(config.channels.fsm_command, &m);
  }
  void sendArm(double duration, int seq) {
    fsm_command_lcmt m{};
    m.sequence = seq;
    m.control_mode = kArmCommand;
    m.arm_duration = duration;
    lcm.publish(config.channels.fsm_command, &m);
  }
  void sendJump(const JumpTask& t, int seq) {
    const jump_command_lcmt m = commandFromTask(t, seq, 0);
    lcm.publish(config.channels.jump_command, &m);
  }
  lcm::LCM lcm;
  TrajectoryLibrary library;
  TestRobotBridge bridge;
  JumpController ctrl;
  ProcessConfig config;
  ControllerProcess process;
  StatusSink sink;
};

JumpTask frontJump(double d) {
  JumpTask t = defaultTask(JumpFamily::kFrontJump);
  t.distance = d;
  return t;
}

TEST_F(LcmProcess, StandUpAndJumpThroughMessages) {
  ASSERT_TRUE(lcm.good());
  sendMode(1, 1);
  steps(1);
  EXPECT_EQ(process.processStatus().fsm_command_sequence, 1);
  EXPECT_EQ(process.processStatus().fsm_command_response, "");
  steps(1700);
  ASSERT_EQ(ctrl.status().state, FsmStateName::kBalanceStand);
  sendJump(frontJump(0.2), 1);  // not armed
  steps(1);
  EXPECT_NE(ctrl.status().last_refusal.find("not armed"), std::string::npos) << ctrl.status().last_refusal;
  sendArm(10, 2);
  steps(1);
  ASSERT_TRUE(process.arming().armed()) << process.processStatus().fsm_command_response;
  sendJump(frontJump(0.2), 2);
  steps(2000);
  const JumpStatus s = ctrl.status();
  EXPECT_EQ(s.jumps_completed, 1u) << s.fault << s.last_refusal;
  EXPECT_FALSE(process.arming().armed()) << "each jump ends the arm";
  EXPECT_EQ(process.arming().disarmReason(), "jump completed");
  // The status stream reached a subscriber on the same LCM (memq delivers in handle()).
  lcm.handleTimeout(0);
  while (lcm.handleTimeout(0) > 0) {
  }
  EXPECT_GT(sink.count, 10);
  EXPECT_EQ(sink.last.jumps_completed, 1);
  EXPECT_EQ(std::string(sink.last.fsm_state_name), "BALANCE_STAND");
}

TEST_F(LcmProcess, RefusedModeAndStaleModeSequenceReported) {
  sendMode(3, 1);  // balance stand from passive
  steps(1);
  EXPECT_NE(process.processStatus().fsm_command_response.find("stand up first"), std::string::npos);
  sendMode(1, 1);  // stale sequence
  steps(1);
  EXPECT_NE(process.processStatus().fsm_command_response.find("stale"), std::string::npos);
  sendMode(42, 2);  // unknown mode
  steps(1);
  EXPECT_NE(process.processStatus().fsm_command_response.find("unknown control mode"), std::string::npos);
  EXPECT_EQ(ctrl.status().state, FsmStateName::kPassive);
}

TEST_F(LcmProcess, DampingIsAcceptedWhateverItsSequenceNumber) {
  sendMode(1, std::numeric_limits<int32_t>::max());  // stand up; no later sequence number can exceed it
  steps(200);
  ASSERT_EQ(ctrl.status().state, FsmStateName::kStandUp);
  sendMode(3, 5);  // an ordinary stale command stays refused
  steps(1);
  EXPECT_NE(process.processStatus().fsm_command_response.find("stale"), std::string::npos);
  sendMode(99, 0);  // a client that restarted its counter sends the e-stop
  steps(1);
  EXPECT_EQ(process.processStatus().fsm_command_response, "");
  EXPECT_EQ(ctrl.status().state, FsmStateName::kDamping);
  EXPECT_EQ(process.processStatus().fsm_command_sequence, std::numeric_limits<int32_t>::max());
  sendMode(0, 0);  // passive, the way out of damping: also never stale
  steps(1);
  EXPECT_EQ(ctrl.status().state, FsmStateName::kPassive);
}

TEST_F(LcmProcess, FloodIsHandledBoundedPerTick) {
  // 10 000 jump commands at once: the process handles at most max_messages_per_tick between two ticks, so
  // the loop keeps its rate; every one is refused (passive). (memq:// keeps every message; over UDP LCM also
  // drops beyond subscription_queue_capacity: see the two-process session.)
  for (int i = 1; i <= 10000; ++i) sendJump(frontJump(0.2), i);
  const int per_tick = config.max_messages_per_tick;
  steps(1);
  EXPECT_EQ(process.processStatus().commands_received, per_tick);
  steps(100);
  EXPECT_EQ(process.processStatus().commands_received, 101 * per_tick);
  EXPECT_EQ(ctrl.status().requests_accepted, 0u);
  EXPECT_EQ(ctrl.status().requests_refused, static_cast<uint32_t>(101 * per_tick));
  EXPECT_EQ(ctrl.status().state, FsmStateName::kPassive);
  EXPECT_EQ(ctrl.status().ticks, 101u);
}

// run() times every tick's own work and the part of it the thread was not running, paced or not.
TEST_F(LcmProcess, EveryTickIsTimed) {
  RunLimits limits;
  limits.duration = 0.05;
  const long ticks = process.run(limits);
  ASSERT_GT(ticks, 0);
  EXPECT_EQ(process.tickWork().count(), ticks);
  EXPECT_EQ(process.tickStall().count(), ticks);
  EXPECT_GT(process.tickWork().max(), 0.0);
  EXPECT_LE(process.tickStall().max(), process.tickWork().max());
}

TEST(LcmMessages, TaskConversionsRoundTripAndRefuseOffAxisTargets) {
  JumpTask flip = defaultTask(JumpFamily::kLeftFlip);
  flip.distance = 0.3;
  jump_command_lcmt m = commandFromTask(flip, 7, 0);
  EXPECT_EQ(m.target_position[1], 0.3) << "frontal families move along y";
  EXPECT_EQ(m.target_rpy[0], flip.rotation) << "and rotate about x";
  JumpTask back;
  std::string why;
  ASSERT_TRUE(taskFromCommand(m, &back, &why)) << why;
  EXPECT_EQ(back.family, JumpFamily::kLeftFlip);
  EXPECT_EQ(back.distance, 0.3);
  EXPECT_EQ(back.rotation, flip.rotation);
  m.target_position[0] = 0.1;  // x for a frontal family
  EXPECT_FALSE(taskFromCommand(m, &back, &why));
  EXPECT_NE(why.find("off the family's axis"), std::string::npos) << why;
  m = commandFromTask(frontJump(0.2), 8, 0);
  m.target_rpy[2] = 0.5;
  EXPECT_FALSE(taskFromCommand(m, &back, &why));
  m = commandFromTask(frontJump(0.2), 8, 0);
  m.num_obstacles = 9;
  EXPECT_FALSE(taskFromCommand(m, &back, &why));
  // NaN passes through to the controller, which refuses it with its own reason.
  m = commandFromTask(frontJump(0.2), 8, 0);
  m.target_position[0] = std::numeric_limits<double>::quiet_NaN();
  EXPECT_TRUE(taskFromCommand(m, &back, &why));
  EXPECT_TRUE(std::isnan(back.distance));
}

TEST(LcmMessages, EncodedStatusDecodesWithTheSameFields) {
  JumpStatus s;
  s.state = FsmStateName::kJump;
  s.stage = JumpStage::kFlight;
  s.last_refusal = "jump already pending or in progress";
  s.jumps_completed = 3;
  s.stop_latched = "passive";
  ProcessStatus p;
  p.fsm_command_sequence = 4;
  p.loop_ticks_timed = 10000;
  p.loop_lateness_p99 = 46e-6;
  const jump_status_lcmt m = statusMessage(s, p, 123);
  std::vector<uint8_t> buf(m.getEncodedSize());
  ASSERT_EQ(m.encode(buf.data(), 0, static_cast<int>(buf.size())), static_cast<int>(buf.size()));
  jump_status_lcmt d;
  ASSERT_EQ(d.decode(buf.data(), 0, static_cast<int>(buf.size())), static_cast<int>(buf.size()));
  EXPECT_EQ(d.fsm_state, 9);
  EXPECT_EQ(d.fsm_state_name, "JUMP");
  EXPECT_EQ(d.jump_stage_name, "flight");
  EXPECT_EQ(d.last_refusal, s.last_refusal);
  EXPECT_EQ(d.jumps_completed, 3);
  EXPECT_EQ(d.fsm_command_sequence, 4);
  EXPECT_EQ(d.timestamp_us, 123);
  EXPECT_EQ(d.stop_latched, "passive");
  EXPECT_EQ(d.loop_ticks_timed, 10000);
  EXPECT_EQ(d.loop_lateness_p99, 46e-6);
}

}  // namespace
}  // namespace jump::fsm
