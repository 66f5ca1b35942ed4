// Host-side tests of the robot interface (no CAN needed): codec bytes and round trip, range clamping, special
// frames, joint-to-motor mapping signs and ratios, configuration validation, the motor firmware's impedance law
// and 25 ms timeout, IMU frames, and that a socket on a machine without the interface fails with a clear error.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <random>
#include <thread>

#include <sys/socket.h>
#include <unistd.h>

#include <linux/can/error.h>

#include "jump/robot_model.h"
#include "jump/config_dir.h"
#include "jump_can/bus_budget.h"
#include "jump_can/bus_manager.h"
#include "jump_can/can_bridge.h"
#include "jump_can/can_config.h"
#include "jump_can/can_socket.h"
#include "jump_can/imu_frames.h"
#include "jump_can/joint_mapping.h"
#include "jump_can/motor_codec.h"
#include "jump_can/motor_firmware.h"
#include "../support/config_edit.h"

#ifdef JUMP_HAVE_FSM
#include "jump_fsm/controller_config.h"
#endif

using namespace jump;
using namespace jump::can;

namespace {

const MotorRanges kDefault{{-12.5, 12.5}, {-65, 65}, {0, 500}, {0, 5}, {-18, 18}};

std::string canConfigPath(const std::string& name) { return ::jump::configDir() + "/robot_interface/" + name; }

int motorIndex(int leg, int joint) { return leg * 3 + joint; }

}  // namespace

TEST(MotorCodec, ZeroCommandHasTheDocumentedBytes) {
  // p 0 -> 32768 (0x8000), v 0 -> 2048 (0x800), kp 0, kd 0, t 0 -> 2048.
  const CommandPayload p = encodeCommand(MotorCommand{}, kDefault);
  const CommandPayload expected{0x80, 0x00, 0x80, 0x00, 0x00, 0x00, 0x08, 0x00};
  EXPECT_EQ(p, expected);
}

TEST(MotorCodec, RangeEndsMapToTheCodeEnds) {
  MotorCommand lo{-12.5, -65, 0, 0, -18};
  MotorCommand hi{12.5, 65, 500, 5, 18};
  EXPECT_EQ(encodeCommand(lo, kDefault), (CommandPayload{0, 0, 0, 0, 0, 0, 0, 0}));
  EXPECT_EQ(encodeCommand(hi, kDefault), (CommandPayload{0xFF, 0xFF, 0xFF, 0xFF, 0xFF, 0xFF, 0xFF, 0xFF}));
  // Bit fields do not bleed into each other: only kp at its maximum.
  MotorCommand kp_only{-12.5, -65, 500, 0, -18};
  EXPECT_EQ(encodeCommand(kp_only, kDefault), (CommandPayload{0, 0, 0, 0x0F, 0xFF, 0, 0, 0}));
  MotorCommand kd_only{-12.5, -65, 0, 5, -18};
  EXPECT_EQ(encodeCommand(kd_only, kDefault), (CommandPayload{0, 0, 0, 0, 0, 0xFF, 0xF0, 0}));
}

TEST(MotorCodec, RoundTripWithinHalfAStep) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(0, 1);
  for (int i = 0; i < 2000; ++i) {
    MotorCommand c{-12.5 + 25 * u(rng), -65 + 130 * u(rng), 500 * u(rng), 5 * u(rng), -18 + 36 * u(rng)};
    int clamped = -1;
    const MotorCommand d = decodeCommand(encodeCommand(c, kDefault, &clamped), kDefault);
    EXPECT_EQ(clamped, 0);
    EXPECT_NEAR(d.p_des, c.p_des, 0.5 * 25 / 65535 + 1e-12);
    EXPECT_NEAR(d.v_des, c.v_des, 0.5 * 130 / 4095 + 1e-12);
    EXPECT_NEAR(d.kp, c.kp, 0.5 * 500 / 4095 + 1e-12);
    EXPECT_NEAR(d.kd, c.kd, 0.5 * 5.0 / 4095 + 1e-12);
    EXPECT_NEAR(d.t_ff, c.t_ff, 0.5 * 36 / 4095 + 1e-12);
  }
}

TEST(MotorCodec, OutOfRangeCommandsAreClampedAndCounted) {
  MotorCommand c{20.0, -100.0, 600.0, -1.0, 30.0};
  int clamped = 0;
  const MotorCommand d = decodeCommand(encodeCommand(c, kDefault, &clamped), kDefault);
  EXPECT_EQ(clamped, 5);
  EXPECT_DOUBLE_EQ(d.p_des, 12.5);
  EXPECT_DOUBLE_EQ(d.v_des, -65.0);
  EXPECT_DOUBLE_EQ(d.kp, 500.0);
  EXPECT_DOUBLE_EQ(d.kd, 0.0);
  EXPECT_DOUBLE_EQ(d.t_ff, 18.0);
  // NaN must not produce an undefined code, nor an end of the range: it maps to zero (within one step).
  MotorCommand n{std::nan(""), std::nan(""), 0, 0, std::nan("")};
  const MotorCommand dn = decodeCommand(encodeCommand(n, kDefault), kDefault);
  EXPECT_NEAR(dn.p_des, 0.0, 25.0 / 65535);
  EXPECT_NEAR(dn.v_des, 0.0, 130.0 / 4095);
  EXPECT_NEAR(dn.t_ff, 0.0, 36.0 / 4095);
  MotorCommand nan_gain{0, 0, std::nan(""), std::nan(""), 0};
  int nan_clamped = 0;
  const MotorCommand dg = decodeCommand(encodeCommand(nan_gain, kDefault, &nan_clamped), kDefault);
  EXPECT_DOUBLE_EQ(dg.kp, 0.0);
  EXPECT_DOUBLE_EQ(dg.kd, 0.0);
  EXPECT_EQ(nan_clamped, 2);
}

TEST(MotorCodec, RangesAreDataPerModel) {
  const MotorRanges wide{{-12.5, 12.5}, {-65, 65}, {0, 500}, {0, 5}, {-24, 24}};
  MotorCommand c;
  c.t_ff = 20.0;
  EXPECT_NEAR(decodeCommand(encodeCommand(c, wide), wide).t_ff, 20.0, 0.01);
  EXPECT_DOUBLE_EQ(decodeCommand(encodeCommand(c, kDefault), kDefault).t_ff, 18.0);
}

TEST(MotorCodec, ReplyBytesAndLengths) {
  // [id, p>>8, p&FF, v>>4, (v&F)<<4 | t>>8, t&FF]: p max, v min, t max.
  const uint8_t six[6] = {2, 0xFF, 0xFF, 0x00, 0x0F, 0xFF};
  MotorReply r;
  ASSERT_EQ(decodeReply(six, 6, kDefault, &r), DecodeError::kNone);
  EXPECT_EQ(r.motor_id, 2);
  EXPECT_DOUBLE_EQ(r.position, 12.5);
  EXPECT_DOUBLE_EQ(r.velocity, -65.0);
  EXPECT_DOUBLE_EQ(r.torque, 18.0);
  EXPECT_FALSE(r.bus_voltage.has_value());
  const uint8_t seven[7] = {3, 0x80, 0x00, 0x80, 0x08, 0x00, 120};
  ASSERT_EQ(decodeReply(seven, 7, kDefault, &r), DecodeError::kNone);
  ASSERT_TRUE(r.bus_voltage.has_value());
  EXPECT_DOUBLE_EQ(*r.bus_voltage, 24.0);
  for (int bad : {0, 3, 5, 8}) EXPECT_EQ(decodeReply(seven, bad, kDefault, &r), DecodeError::kWrongLength) << bad;

  MotorReply in;
  in.motor_id = 1;
  in.position = -3.2;
  in.velocity = 10.5;
  in.torque = -7.25;
  int length = 0;
  const auto bytes = encodeReply(in, kDefault, &length);
  EXPECT_EQ(length, 6);
  ASSERT_EQ(decodeReply(bytes.data(), length, kDefault, &r), DecodeError::kNone);
  EXPECT_NEAR(r.position, in.position, 25.0 / 65535);
  EXPECT_NEAR(r.velocity, in.velocity, 130.0 / 4095);
  EXPECT_NEAR(r.torque, in.torque, 36.0 / 4095);
}

TEST(MotorCodec, SpecialFrames) {
  EXPECT_EQ(specialFramePayload(SpecialFrame::kEnterMotorMode),
            (CommandPayload{0xFF, 0xFF, 0xFF, 0xFF, 0xFF, 0xFF, 0xFF, 0xFC}));
  EXPECT_EQ(asSpecialFrame(specialFramePayload(SpecialFrame::kExitMotorMode)), SpecialFrame::kExitMotorMode);
  EXPECT_EQ(asSpecialFrame(specialFramePayload(SpecialFrame::kSetZero)), SpecialFrame::kSetZero);
  EXPECT_FALSE(asSpecialFrame(CommandPayload{0xFF, 0xFF, 0xFF, 0xFF, 0xFF, 0xFF, 0xFF, 0xFB}).has_value());
  EXPECT_FALSE(asSpecialFrame(CommandPayload{0xFF, 0xFF, 0xFF, 0xFF, 0xFF, 0xFE, 0xFF, 0xFC}).has_value());
}

TEST(JointMapping, ShippedSignsOffsetsAndKneeRatio) {
  const CanConfig c = loadCanConfig(canConfigPath("can.yaml"));
  // Hip: a positive (forward) hip swing turns the right-leg motors negative and the left-leg motors positive.
  EXPECT_DOUBLE_EQ(c.motors[motorIndex(kFR, kHip)].map.motorPosition(0.5), -0.5);
  EXPECT_DOUBLE_EQ(c.motors[motorIndex(kFL, kHip)].map.motorPosition(0.5), 0.5);
  EXPECT_DOUBLE_EQ(c.motors[motorIndex(kRR, kHip)].map.motorPosition(0.5), -0.5);
  EXPECT_DOUBLE_EQ(c.motors[motorIndex(kRL, kHip)].map.motorPosition(0.5), 0.5);
  // Ab/ad: front motors negative, rear positive (Cheetah-Software abad_side_sign).
  EXPECT_DOUBLE_EQ(c.motors[motorIndex(kFR, kAbad)].map.motorPosition(0.2), -0.2);
  EXPECT_DOUBLE_EQ(c.motors[motorIndex(kFL, kAbad)].map.motorPosition(0.2), -0.2);
  EXPECT_DOUBLE_EQ(c.motors[motorIndex(kRR, kAbad)].map.motorPosition(0.2), 0.2);
  EXPECT_DOUBLE_EQ(c.motors[motorIndex(kRL, kAbad)].map.motorPosition(0.2), 0.2);
  // Knee: offset 0.3 rad (extension stop) and belt ratio 1.555; stand knee 1.6 rad.
  const JointMap& fl_knee = c.motors[motorIndex(kFL, kKnee)].map;
  const JointMap& fr_knee = c.motors[motorIndex(kFR, kKnee)].map;
  EXPECT_NEAR(fl_knee.motorPosition(1.6), 1.555 * 1.3, 1e-12);
  EXPECT_NEAR(fr_knee.motorPosition(1.6), -1.555 * 1.3, 1e-12);
  EXPECT_NEAR(fl_knee.motorPosition(0.3), 0.0, 1e-12);
  // 24 Nm at the knee joint is 15.4 Nm at its motor: inside the 18 Nm model; the joint gets the ratio back.
  EXPECT_NEAR(fl_knee.motorTorque(24.0), 24.0 / 1.555, 1e-12);
  EXPECT_LT(std::abs(fl_knee.motorTorque(24.0)), c.motors[motorIndex(kFL, kKnee)].ranges.torque.max);
  EXPECT_NEAR(fr_knee.motorTorque(24.0), -24.0 / 1.555, 1e-12);
  // Gains scale with the ratio squared; signs do not flip gains.
  EXPECT_NEAR(fr_knee.motorStiffness(100.0), 100.0 / (1.555 * 1.555), 1e-12);
  EXPECT_GT(fr_knee.motorStiffness(100.0), 0.0);
  EXPECT_EQ(c.motors[motorIndex(kRL, kKnee)].motor_id, 3u);
  EXPECT_EQ(c.motors[motorIndex(kRL, kAbad)].motor_id, 1u);
  EXPECT_EQ(c.motors[motorIndex(kRR, kHip)].bus, kRR);
}

TEST(JointMapping, RoundTripOfCommandsAndStatesForEveryJoint) {
  const CanConfig c = loadCanConfig(canConfigPath("can.yaml"));
  for (int m = 0; m < kNumJoints; ++m) {
    const JointMap& map = c.motors[m].map;
    const JointCommand j{0.7, -3.0, 40.0, 1.2, -5.0};
    const JointCommand back = toJoint(map, toMotor(map, j));
    EXPECT_NEAR(back.q_des, j.q_des, 1e-12);
    EXPECT_NEAR(back.qd_des, j.qd_des, 1e-12);
    EXPECT_NEAR(back.kp, j.kp, 1e-12);
    EXPECT_NEAR(back.kd, j.kd, 1e-12);
    EXPECT_NEAR(back.tau_ff, j.tau_ff, 1e-12);
    // The motor-frame impedance law gives the joint-frame one: same torque at the joint.
    const double q = 0.4, qd = 1.5;
    const MotorCommand mc = toMotor(map, j);
    const double tau_motor = mc.kp * (mc.p_des - map.motorPosition(q)) + mc.kd * (mc.v_des - map.motorVelocity(qd)) + mc.t_ff;
    const double tau_joint = j.kp * (j.q_des - q) + j.kd * (j.qd_des - qd) + j.tau_ff;
    EXPECT_NEAR(map.jointTorque(tau_motor), tau_joint, 1e-9) << "motor " << m;
  }
}

TEST(CanConfig, VcanConfigMatchesTheRobotExceptInterfacesAndTiming) {
  const CanConfig robot = loadCanConfig(canConfigPath("can.yaml"));
  const CanConfig vcan = loadCanConfig(canConfigPath("can_vcan.yaml"));
  EXPECT_EQ(robot.master_id, vcan.master_id);
  EXPECT_EQ(robot.imu.base_id, vcan.imu.base_id);
  for (int m = 0; m < kNumJoints; ++m) {
    EXPECT_EQ(robot.motors[m].motor_id, vcan.motors[m].motor_id);
    EXPECT_EQ(robot.motors[m].model, vcan.motors[m].model);
    EXPECT_EQ(robot.motors[m].map.sign, vcan.motors[m].map.sign);
    EXPECT_EQ(robot.motors[m].map.offset, vcan.motors[m].map.offset);
    EXPECT_EQ(robot.motors[m].map.ratio, vcan.motors[m].map.ratio);
    EXPECT_EQ(robot.motors[m].ranges.torque.max, vcan.motors[m].ranges.torque.max);
  }
  for (int b = 0; b < kNumLegs; ++b) EXPECT_EQ("v" + robot.bus_interfaces[b], vcan.bus_interfaces[b]);
}

TEST(CanConfig, EveryProblemIsListedOnce) {
  const std::string path = ::testing::TempDir() + "/bad_can.yaml";
  {
    std::ifstream in(canConfigPath("can.yaml"));
    std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    auto replace = [&text](const std::string& from, const std::string& to) {
      const auto at = text.find(from);
      ASSERT_NE(at, std::string::npos) << from;
      text.replace(at, from.size(), to);
    };
    replace("FL: can1", "FL: can0");                          // two legs on one bus
    replace("knee: {id: 3, model: mini_cheetah,", "knee: {id: 3, model: mini_cheetha,");  // unknown model
    replace("RL: [ 1,  1,  1]", "RL: [ 1,  0.5,  1]");        // not a sign
    replace("torque: [-18.0, 18.0]", "torque: [18.0, -18.0]");  // min above max
    replace("hip:  {id: 2,", "hip:  {id: 300,");                // the reply's byte 0 cannot name it
    std::ofstream out(path);
    out << text;
  }
  try {
    loadCanConfig(path);
    FAIL() << "a bad config loaded";
  } catch (const ConfigError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("used by two legs"), std::string::npos) << what;
    EXPECT_NE(what.find("unknown motor model 'mini_cheetha'"), std::string::npos) << what;
    EXPECT_NE(what.find("joint_sign.RL"), std::string::npos) << what;
    EXPECT_NE(what.find("motor_models.mini_cheetah.torque"), std::string::npos) << what;
    EXPECT_NE(what.find("id: must be 1..255"), std::string::npos) << what;
    size_t problems = 0;
    for (size_t at = what.find("\n  - "); at != std::string::npos; at = what.find("\n  - ", at + 1)) ++problems;
    EXPECT_EQ(problems, 5u) << what;
    EXPECT_NE(what.find(path), std::string::npos) << what;
  }
  EXPECT_THROW(loadCanConfig(::testing::TempDir() + "/does_not_exist.yaml"), ConfigError);
}

TEST(CanConfig, AMisspeltKeyIsRefusedByItsPath) {
  test::expectRefusals(canConfigPath("can.yaml"), loadCanConfig, {
      {"  reply_deadline_s:", "  reply_deadline:", "unknown key timing.reply_deadline"},
      {"zero_on_enable:", "zero_on_enabled:", "unknown key zero_on_enabled"},
      {"    kd: [0.0, 5.0]            # Nm s/rad", "    kdd: [0.0, 5.0]", "unknown key motor_models.mini_cheetah.kdd"},
      {"knee: {id: 3,", "knee: {idd: 3, id: 3,", "unknown key motors.knee.idd"}});
}

TEST(CanConfig, ANonNumberIsRefusedNeverZero) {
  test::expectRefusals(canConfigPath("can.yaml"), loadCanConfig, {
      {"master_id: 0 ", "master_id: zero ", "master_id is not an integer"},
      {"bitrate: 1000000 ", "bitrate: 1e6x ", "bitrate is not an integer"},
      {"control_period_s: 0.001", "control_period_s: 1ms", "timing.control_period_s is not a number"},
      {"ratio: 1.555}", "ratio: fast}", "motors.knee.ratio is not a number"},
      {"FR: [0.0, 0.0, 0.3]", "FR: [0.0, \"\", 0.3]", "joint_offset.FR[1] is not a number"}});
}

TEST(CanConfig, GainLimitsBeyondAMotorModelAreListedPerMotor) {
  const CanConfig c = loadCanConfig(canConfigPath("can.yaml"));
  EXPECT_TRUE(gainLimitProblems(c, Vec3(500, 500, 1209), Vec3(5, 5, 12)).empty());
  // The controller's old scalar max_kd 10: ab/ad and hip motors (ratio 1) clamp at KD_MAX 5; the knee's 10 is
  // 10 / 1.555^2 = 4.1 at its motor.
  const auto kd = gainLimitProblems(c, Vec3(500, 500, 1209), Vec3(10, 10, 10));
  ASSERT_EQ(kd.size(), 8u);
  int hips = 0;
  for (const std::string& p : kd) {
    EXPECT_EQ(p.find("knee"), std::string::npos) << p;
    EXPECT_NE(p.find("KD_MAX 5"), std::string::npos) << p;
    hips += p.find("FR hip") != std::string::npos || p.find("FL hip") != std::string::npos ||
            p.find("RR hip") != std::string::npos || p.find("RL hip") != std::string::npos;
  }
  EXPECT_EQ(hips, 4);
  const auto kp = gainLimitProblems(c, Vec3(500, 500, 1300), Vec3(5, 5, 12));  // 537 Nm/rad at the knee motor
  ASSERT_EQ(kp.size(), 4u);
  EXPECT_NE(kp[0].find("knee"), std::string::npos) << kp[0];
  EXPECT_NE(kp[0].find("KP_MAX"), std::string::npos) << kp[0];
}

#ifdef JUMP_HAVE_FSM
TEST(CanConfig, ShippedControllerGainLimitsAreWhatTheShippedMotorsApply) {
  const fsm::ControllerConfig cc = fsm::loadControllerConfig(fsm::defaultControllerConfigPath());
  for (const std::string& path : {canConfigPath("can.yaml"), canConfigPath("can_vcan.yaml")}) {
    const auto problems = gainLimitProblems(loadCanConfig(path), cc.max_kp, cc.max_kd);
    EXPECT_TRUE(problems.empty()) << path << ": " << (problems.empty() ? "" : problems[0]);
  }
}
#endif

TEST(MotorFirmware, SpecialFramesImpedanceLawClampAndTimeout) {
  MotorFirmware fw(2, kDefault, 0.025);
  const CommandPayload enter = specialFramePayload(SpecialFrame::kEnterMotorMode);
  EXPECT_FALSE(fw.motorMode());
  MotorCommand c{1.0, 0.0, 10.0, 0.5, 0.3};
  CommandPayload p = encodeCommand(c, kDefault);
  // Commands outside motor mode are stored but drive nothing.
  EXPECT_TRUE(fw.onFrame(p.data(), 8, 0.0, 0.0));
  EXPECT_DOUBLE_EQ(fw.torque(0.0, 0.0, 0.0), 0.0);
  EXPECT_TRUE(fw.onFrame(enter.data(), 8, 0.001, 0.0));
  EXPECT_TRUE(fw.motorMode());
  EXPECT_TRUE(fw.onFrame(p.data(), 8, 0.002, 0.0));
  const MotorCommand d = decodeCommand(p, kDefault);
  const double expected = d.kp * (d.p_des - 0.2) + d.kd * (d.v_des - 1.0) + d.t_ff;
  EXPECT_NEAR(fw.torque(0.2, 1.0, 0.003), expected, 1e-12);
  // Clamped to the model's torque range.
  MotorCommand hard{12.0, 0.0, 500.0, 0.0, 0.0};
  p = encodeCommand(hard, kDefault);
  fw.onFrame(p.data(), 8, 0.004, 0.0);
  EXPECT_DOUBLE_EQ(fw.torque(-12.0, 0.0, 0.005), 18.0);
  // 25 ms without a frame: limp.
  EXPECT_DOUBLE_EQ(fw.torque(-12.0, 0.0, 0.004 + 0.024), 18.0);
  EXPECT_DOUBLE_EQ(fw.torque(-12.0, 0.0, 0.004 + 0.026), 0.0);
  // Frames of another length are ignored and do not reset the timeout.
  const uint8_t short_frame[3] = {1, 2, 3};
  EXPECT_FALSE(fw.onFrame(short_frame, 3, 0.03, 0.0));
  EXPECT_DOUBLE_EQ(fw.torque(-12.0, 0.0, 0.031), 0.0);
  // Set zero: the reply then reads the position relative to the new zero.
  const CommandPayload zero = specialFramePayload(SpecialFrame::kSetZero);
  fw.onFrame(zero.data(), 8, 0.04, 0.75);
  EXPECT_NEAR(fw.reply(1.0, 0.0, 0.041).position, 0.25, 1e-12);
  EXPECT_EQ(fw.reply(1.0, 0.0, 0.041).motor_id, 2);
  // Exit: limp again.
  const CommandPayload exit_frame = specialFramePayload(SpecialFrame::kExitMotorMode);
  fw.onFrame(p.data(), 8, 0.05, 0.0);
  fw.onFrame(exit_frame.data(), 8, 0.051, 0.0);
  EXPECT_FALSE(fw.motorMode());
  EXPECT_DOUBLE_EQ(fw.torque(-12.0, 0.0, 0.052), 0.0);
}

TEST(ImuFrames, RoundTripAndSequenceChecks) {
  ImuSample s;
  s.orientation = Quat(Eigen::AngleAxisd(0.3, Vec3(0.2, 1.0, -0.1).normalized()));
  s.gyro_B = Vec3(1.5, -12.0, 0.25);
  s.accel_B = Vec3(0.5, -2.0, 30.0);
  s.pos_W = Vec3(0.4, -0.02, 0.55);
  s.vel_W = Vec3(1.2, 0.0, -2.5);
  s.has_body_position = true;
  s.sequence = 513;
  const auto frames = encodeImu(s, 0x100);
  ImuAssembler a(0x100);
  EXPECT_FALSE(a.add(0x0FF, frames[0].data.data(), 8));
  EXPECT_FALSE(a.add(0x100, frames[0].data.data(), 7));
  for (int i = 0; i < 3; ++i) a.add(frames[i].can_id, frames[i].data.data(), 8);
  EXPECT_TRUE(a.complete());
  EXPECT_FALSE(a.sample().has_body_position);
  for (int i = 3; i < 5; ++i) a.add(frames[i].can_id, frames[i].data.data(), 8);
  const ImuSample r = a.sample();
  EXPECT_TRUE(r.has_body_position);
  EXPECT_LT(r.orientation.angularDistance(s.orientation), 1e-4);
  EXPECT_LT((r.gyro_B - s.gyro_B).norm(), 2e-3);
  EXPECT_LT((r.accel_B - s.accel_B).norm(), 4e-3);
  EXPECT_LT((r.pos_W - s.pos_W).norm(), 2e-4);
  EXPECT_LT((r.vel_W - s.vel_W).norm(), 2e-3);
  EXPECT_EQ(r.sequence, 513);
  // Gyro and accel of different samples do not make a complete one.
  ImuAssembler b(0x100);
  s.sequence = 514;
  const auto next = encodeImu(s, 0x100);
  b.add(frames[0].can_id, frames[0].data.data(), 8);
  b.add(frames[1].can_id, frames[1].data.data(), 8);
  b.add(next[2].can_id, next[2].data.data(), 8);
  EXPECT_FALSE(b.complete());
}

TEST(ImuFrames, AZeroOrGarbageQuaternionNeverCompletesASample) {
  ImuSample s;
  s.sequence = 7;
  const auto frames = encodeImu(s, 0x100);
  const std::array<uint8_t, 8> zeros{};
  const std::array<uint8_t, 8> garbage{0x7F, 0x7F, 0x7F, 0x7F, 0x7F, 0x7F, 0x7F, 0x7F};  // every component ~1: norm 2
  for (const std::array<uint8_t, 8>* bad : {&zeros, &garbage}) {
    ImuAssembler a(0x100);
    EXPECT_FALSE(a.add(0x100, bad->data(), 8));
    a.add(frames[1].can_id, frames[1].data.data(), 8);
    a.add(frames[2].can_id, frames[2].data.data(), 8);
    EXPECT_FALSE(a.complete()) << "an implausible quaternion must not pass as level";
    EXPECT_EQ(a.refusedQuaternions(), 1u);
    // A good quaternion after a bad one (of a valid sample) completes it.
    EXPECT_TRUE(a.add(frames[0].can_id, frames[0].data.data(), 8));
    EXPECT_TRUE(a.complete());
  }
  // A bad quaternion also withdraws a good one received before it in the same sample.
  ImuAssembler b(0x100);
  for (int i = 0; i < 3; ++i) b.add(frames[i].can_id, frames[i].data.data(), 8);
  ASSERT_TRUE(b.complete());
  b.add(0x100, zeros.data(), 8);
  EXPECT_FALSE(b.complete());
}

TEST(ImuFrames, ExtendedRemoteAndErrorFramesAreNotImuFrames) {
  const auto frames = encodeImu(ImuSample{}, 0x100);
  ImuAssembler a(0x100);
  // CAN_ERR_RESTARTED is error class 0x100: masked to a standard id it would be the quaternion frame.
  for (uint32_t flag : {CAN_EFF_FLAG, CAN_RTR_FLAG, CAN_ERR_FLAG}) {
    for (int i = 0; i < 3; ++i) EXPECT_FALSE(a.add(frames[i].can_id | flag, frames[i].data.data(), 8)) << flag;
  }
  EXPECT_FALSE(a.complete());
}

TEST(ImuFrames, BodyPositionExpiresWhenItsFramesStop) {
  ImuSample s;
  s.pos_W = Vec3(0.1, 0.2, 0.3);
  s.has_body_position = true;
  ImuAssembler a(0x100);
  // The bridge's order: a sample is taken when frames 0-2 are in; frames 3-4 of it follow.
  auto tick = [&](uint16_t seq, bool body) {
    s.sequence = seq;
    const auto f = encodeImu(s, 0x100);
    for (int i = 0; i < 3; ++i) a.add(f[i].can_id, f[i].data.data(), 8);
    EXPECT_TRUE(a.complete());
    const ImuSample taken = a.sample();
    a.reset();
    if (body) {
      for (int i = 3; i < 5; ++i) a.add(f[i].can_id, f[i].data.data(), 8);
    }
    return taken.has_body_position;
  };
  EXPECT_FALSE(tick(1, true));  // no body frame yet
  EXPECT_TRUE(tick(2, true));   // the body frames of sample 1: one sample old
  EXPECT_TRUE(tick(3, false));  // those of sample 2 (the last that came)
  EXPECT_FALSE(tick(4, false)) << "motion capture stopped two samples ago: its position is stale";
  EXPECT_FALSE(tick(5, true));
  EXPECT_TRUE(tick(6, true));
  // Position and velocity of different samples are not one body state.
  ImuAssembler b(0x100);
  s.sequence = 9;
  const auto f9 = encodeImu(s, 0x100);
  s.sequence = 10;
  const auto f10 = encodeImu(s, 0x100);
  for (int i = 0; i < 3; ++i) b.add(f10[i].can_id, f10[i].data.data(), 8);
  b.add(f9[3].can_id, f9[3].data.data(), 8);
  b.add(f10[4].can_id, f10[4].data.data(), 8);
  EXPECT_FALSE(b.sample().has_body_position);
}

TEST(CanSocket, MissingInterfaceOrAddressFamilyFailsWithTheReason) {
  // On this machine's kernel (no AF_CAN) socket() fails; on a CAN kernel the interface does not exist.
  try {
    CanSocket s("nosuchcan7");
    FAIL() << "opened a socket on a missing interface";
  } catch (const CanError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("nosuchcan7"), std::string::npos) << what;
    EXPECT_NE(what.find("failed: "), std::string::npos) << what;
  }
  EXPECT_THROW(CanSocket("an_interface_name_too_long"), CanError);
  const RobotModel model = loadRobotModel(defaultRobotConfigPath());
  EXPECT_THROW(makeCanBridge(model, canConfigPath("can.yaml")), CanError);
}

// The bus manager over socketpairs (CanSocket::adopt; what fuzz_bus_manager drives): enter motor mode and a
// tick with every reply, then the refusals a bus counts: a frame of the wrong size, a late reply, an unknown
// motor, an error frame.
TEST(BusManagerSocketpair, TickRepliesAndRefusedFrames) {
  const RobotModel model = loadRobotModel(defaultRobotConfigPath());
  CanConfig config = loadCanConfig(canConfigPath("can.yaml"));
  config.timing.reply_deadline_s = 0.2;
  config.timing.special_frame_timeout_s = 0.2;
  std::array<int, kNumLegs> peers{};
  std::vector<CanSocket> sockets;
  for (int b = 0; b < kNumLegs; ++b) {
    int sv[2];
    ASSERT_EQ(::socketpair(AF_UNIX, SOCK_SEQPACKET | SOCK_NONBLOCK | SOCK_CLOEXEC, 0, sv), 0);
    sockets.push_back(CanSocket::adopt(sv[0], "pair" + std::to_string(b)));
    peers[b] = sv[1];
  }
  EXPECT_THROW(BusManager(config, model, {}), std::invalid_argument);
  BusManager bm(config, model, std::move(sockets));
  EXPECT_EQ(bm.bus(2).interface, "pair2");
  // The motors: every frame read gets a reply at the stand (motor frame through the joint map).
  auto reply = [&](int m, struct can_frame* f) {
    const MotorSlot& slot = config.motors[m];
    JointCommand j;
    j.q_des = model.standJointAngles(slot.leg)[slot.joint];
    MotorReply r;
    r.motor_id = static_cast<int>(slot.motor_id);
    r.position = toMotor(slot.map, j).p_des;
    int length = 0;
    const auto bytes = encodeReply(r, slot.ranges, &length);
    *f = {};
    f->can_id = config.master_id;
    f->can_dlc = static_cast<uint8_t>(length);
    std::memcpy(f->data, bytes.data(), static_cast<size_t>(length));
  };
  auto motors = [&] {
    int answered = 0;
    for (int tries = 0; answered < kNumJoints && tries < 400; ++tries) {
      for (int b = 0; b < kNumLegs; ++b) {
        struct can_frame in;
        while (::read(peers[b], &in, sizeof in) == static_cast<ssize_t>(CAN_MTU)) {
          for (int j = 0; j < kJointsPerLeg; ++j) {
            const int m = b * kJointsPerLeg + j;
            if (config.motors[m].motor_id != in.can_id) continue;
            struct can_frame out;
            reply(m, &out);
            ASSERT_EQ(::write(peers[b], &out, CAN_MTU), static_cast<ssize_t>(CAN_MTU));
            ++answered;
          }
        }
      }
      std::this_thread::sleep_for(std::chrono::microseconds(500));
    }
  };
  std::thread t1(motors);
  EXPECT_TRUE(bm.sendSpecialToAll(SpecialFrame::kEnterMotorMode).empty());
  t1.join();
  std::thread t2(motors);
  const TickReport tick = bm.exchange({});
  t2.join();
  EXPECT_EQ(tick.replies, kNumJoints);
  EXPECT_TRUE(bm.motorsOk()) << ::testing::PrintToString(bm.problems());

  struct can_frame late;
  reply(0, &late);
  ASSERT_EQ(::write(peers[0], &late, CAN_MTU), static_cast<ssize_t>(CAN_MTU));
  const uint8_t fd_sized[CANFD_MTU] = {};
  ASSERT_EQ(::write(peers[0], fd_sized, CANFD_MTU), static_cast<ssize_t>(CANFD_MTU));
  struct can_frame unknown = late;
  unknown.data[0] = 0x7f;
  ASSERT_EQ(::write(peers[0], &unknown, CAN_MTU), static_cast<ssize_t>(CAN_MTU));
  struct can_frame error {};
  error.can_id = CAN_ERR_FLAG | CAN_ERR_BUSOFF;
  error.can_dlc = 8;
  ASSERT_EQ(::write(peers[0], &error, CAN_MTU), static_cast<ssize_t>(CAN_MTU));
  bm.poll();
  const BusCounters& c = bm.bus(0).counters;
  EXPECT_EQ(c.late_replies, 1u);
  EXPECT_EQ(c.malformed, 1u);
  EXPECT_EQ(c.unknown_motor, 1u);
  EXPECT_EQ(c.error_frames, 1u);
  EXPECT_TRUE(bm.bus(0).bus_off);
  EXPECT_FALSE(bm.motorsOk());
  for (int fd : peers) ::close(fd);
}

TEST(BusBudget, ThreeMotorsPerBusAt1kHzAnd1Mbit) {
  EXPECT_EQ(frameBitsNominal(8), 111);
  EXPECT_EQ(frameBitsWorstCase(8), 135);  // 111 + floor(97 / 4)
  EXPECT_EQ(frameBitsNominal(6), 95);
  EXPECT_EQ(frameBitsWorstCase(6), 115);  // 95 + floor(81 / 4)
  const BusBudget b = busBudget(1000000, 0.001);
  EXPECT_EQ(b.bits_per_tick_nominal, 3 * (111 + 95));
  EXPECT_EQ(b.bits_per_tick_worst, 3 * (135 + 115));
  EXPECT_NEAR(b.wire_time_worst_s, 750e-6, 1e-12);
  EXPECT_NEAR(b.load_nominal, 0.618, 1e-12);
  EXPECT_NEAR(b.load_worst, 0.75, 1e-12);
  // The 7-byte reply (bus voltage) adds 8 bits (+2 stuff) per reply.
  EXPECT_EQ(busBudget(1000000, 0.001, 3, 7).bits_per_tick_worst, 3 * (135 + 125));
}
