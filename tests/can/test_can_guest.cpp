// Robot-interface tests that need real SocketCAN (vcan0..vcan4): run by scripts/can/run_hil.sh inside the qemu
// guest (or natively on a CAN kernel), never on a host without CAN. The motors are MotorEmulator instances in a
// thread of this process, speaking over the kernel's vcan exactly as a separate process would.
#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <functional>
#include <thread>

#include <linux/can/error.h>

#include "jump/robot_model.h"
#include "jump/config_dir.h"
#include "jump_can/bus_manager.h"
#include "jump_can/can_bridge.h"
#include "jump_can/can_config.h"
#include "jump_can/can_socket.h"
#include "jump_can/joint_mapping.h"
#include "jump_can/motor_emulator.h"

#ifdef JUMP_HAVE_FSM
#include "jump_fsm/controller_config.h"
#include "jump_fsm/jump_controller.h"
#endif

using namespace jump;
using namespace jump::can;
using Clock = std::chrono::steady_clock;

namespace {

const std::string kVcanConfig = ::jump::configDir() + "/robot_interface/can_vcan.yaml";

// A MotorEmulator with a rigid plant, serving in its own thread until destroyed.
class EmulatorThread {
 public:
  EmulatorThread(const CanConfig& config, const JointVector& q0, const FaultPlan& faults = {},
                 bool lockstep = true)
      : plant_(q0) {
    EmulatorOptions options;
    options.faults = faults;
    options.lockstep = lockstep;
    emulator_ = std::make_unique<MotorEmulator>(config, &plant_, options);
    thread_ = std::thread([this] { emulator_->run(stop_, 120.0); });
  }
  ~EmulatorThread() { stop(); }
  void stop() {
    stop_ = true;
    if (thread_.joinable()) thread_.join();
  }
  // Only after stop().
  const MotorEmulator& emulator() const { return *emulator_; }
  const RigidJointPlant& plant() const { return plant_; }

 private:
  RigidJointPlant plant_;
  std::unique_ptr<MotorEmulator> emulator_;
  std::atomic<bool> stop_{false};
  std::thread thread_;
};

class CanGuest : public ::testing::Test {
 protected:
  void SetUp() override {
    model_ = loadRobotModel(defaultRobotConfigPath());
    config_ = loadCanConfig(kVcanConfig);
    stand_ = model_.standJointVector();
  }
  // Joint-frame PD towards `target` for every motor, in the motor frame.
  std::array<MotorCommand, kNumJoints> holdCommands(const JointVector& target, double kp = 30, double kd = 1) const {
    std::array<MotorCommand, kNumJoints> c;
    for (int m = 0; m < kNumJoints; ++m) c[m] = toMotor(config_.motors[m].map, JointCommand{target[m], 0, kp, kd, 0});
    return c;
  }
  RobotModel model_;
  CanConfig config_;
  JointVector stand_{};
};

// Takes a CAN interface down (as an adapter reset does: the kernel fails its sockets' reads and writes with
// ENETDOWN) and brings it back up when destroyed, so later tests find it up.
class InterfaceDown {
 public:
  explicit InterfaceDown(const std::string& name) : name_(name) {
    ok_ = std::system(("ip link set " + name_ + " down").c_str()) == 0;
  }
  ~InterfaceDown() { (void)std::system(("ip link set " + name_ + " up").c_str()); }
  bool ok() const { return ok_; }

 private:
  std::string name_;
  bool ok_ = false;
};

can_frame frame(uint32_t id, std::initializer_list<uint8_t> bytes) {
  can_frame f{};
  f.can_id = id;
  f.can_dlc = static_cast<uint8_t>(bytes.size());
  int i = 0;
  for (uint8_t b : bytes) f.data[i++] = b;
  return f;
}

}  // namespace

TEST(CanSocketOnVcan, SendReceiveFilterNonBlockingAndMove) {
  CanSocket sender("vcan0");
  CanSocketOptions only_zero;
  only_zero.filters = {exactStandardId(0)};
  CanSocket receiver("vcan0", only_zero);
  can_frame f{};
  // Non-blocking: nothing waiting returns at once.
  const auto t0 = Clock::now();
  EXPECT_FALSE(receiver.receive(&f));
  EXPECT_FALSE(receiver.waitReadable(std::chrono::milliseconds(20)));
  EXPECT_LT(Clock::now() - t0, std::chrono::seconds(1));
  // The filter passes id 0 only.
  ASSERT_TRUE(sender.send(frame(0x005, {1, 2, 3})));
  ASSERT_TRUE(sender.send(frame(0x000, {9, 8, 7, 6, 5, 4})));
  ASSERT_TRUE(receiver.waitReadable(std::chrono::seconds(2)));
  ASSERT_TRUE(receiver.receive(&f));
  EXPECT_EQ(f.can_id, 0u);
  ASSERT_EQ(f.can_dlc, 6);
  EXPECT_EQ(f.data[0], 9);
  EXPECT_EQ(f.data[5], 4);
  EXPECT_FALSE(receiver.receive(&f));
  // A sender does not hear itself.
  EXPECT_FALSE(sender.receive(&f));
  // Move: the new owner works, the old one is empty (no double close).
  CanSocket moved(std::move(receiver));
  EXPECT_EQ(receiver.fd(), -1);  // NOLINT(bugprone-use-after-move): checking the moved-from state is the point
  ASSERT_TRUE(sender.send(frame(0x000, {1, 1, 1, 1, 1, 1})));
  ASSERT_TRUE(moved.waitReadable(std::chrono::seconds(2)));
  EXPECT_TRUE(moved.receive(&f));
  EXPECT_THROW(sender.send(0x001, f.data, 9), CanError);
}

TEST(CanSocketOnVcan, ErrorFramesAreReceivedOnlyWhenAskedAndDecoded) {
  CanSocket injector("vcan1");
  CanSocketOptions with_errors;
  with_errors.receive_error_frames = true;
  CanSocket listener("vcan1", with_errors);
  CanSocketOptions without_errors;
  without_errors.receive_error_frames = false;
  CanSocket deaf("vcan1", without_errors);
  can_frame e{};
  e.can_id = CAN_ERR_FLAG | CAN_ERR_BUSOFF | CAN_ERR_CRTL;
  e.can_dlc = CAN_ERR_DLC;
  e.data[1] = CAN_ERR_CRTL_TX_PASSIVE;
  ASSERT_TRUE(injector.send(e));
  ASSERT_TRUE(listener.waitReadable(std::chrono::seconds(2)));
  can_frame got{};
  ASSERT_TRUE(listener.receive(&got));
  ASSERT_TRUE(got.can_id & CAN_ERR_FLAG);
  const BusErrorInfo info = decodeErrorFrame(got);
  EXPECT_TRUE(info.bus_off);
  EXPECT_TRUE(info.error_passive);
  EXPECT_NE(info.description.find("bus-off"), std::string::npos) << info.description;
  EXPECT_NE(info.description.find("tx-error-passive"), std::string::npos) << info.description;
  EXPECT_FALSE(deaf.waitReadable(std::chrono::milliseconds(50)));
}

TEST_F(CanGuest, EnterMotorModeExchangeAndTrackATarget) {
  EmulatorThread emu(config_, stand_);
  BusManager bus(config_, model_);
  EXPECT_TRUE(bus.sendSpecialToAll(SpecialFrame::kEnterMotorMode).empty());
  EXPECT_TRUE(bus.motorsOk());
  JointVector target = stand_;
  for (int m = 0; m < kNumJoints; ++m) target[m] += (m % 3 == 0 ? 0.1 : -0.2);
  TickReport last;
  for (int t = 0; t < 400; ++t) {
    last = bus.exchange(holdCommands(target));
    ASSERT_EQ(last.replies, kNumJoints) << "tick " << t;
  }
  EXPECT_TRUE(bus.motorsOk());
  // The replies, mapped back to the joint frame, show every joint at its target.
  for (int m = 0; m < kNumJoints; ++m) {
    const JointState s = toJoint(config_.motors[m].map, bus.link(m).last_reply);
    EXPECT_NEAR(s.q, target[m], 0.02) << "motor " << m;
  }
  EXPECT_LT(last.round_trip, std::chrono::duration<double>(config_.timing.reply_deadline_s));
  EXPECT_TRUE(bus.sendSpecialToAll(SpecialFrame::kExitMotorMode).empty());
  EXPECT_FALSE(bus.motorsOk());
  emu.stop();
  EXPECT_FALSE(emu.emulator().anyMotorMode());
  EXPECT_TRUE(emu.emulator().allExited());
  // The plant itself (ground truth) reached the target: the torques went the right way.
  for (int m = 0; m < kNumJoints; ++m) EXPECT_NEAR(emu.plant().q()[m], target[m], 0.03) << "motor " << m;
}

TEST_F(CanGuest, RealTimeFirmwareGoesLimpAfter25msWithoutFrames) {
  // Real-time clock: the rigid plant follows the wall clock. One command with 2 Nm feed-forward on FR ab/ad,
  // then 300 ms of CAN silence. The firmware drives for 25 ms only: the joint reaches about 2.5 rad/s and
  // coasts (damping 0.05, inertia 0.02: time constant 0.4 s) about 0.53 rad; driven for all 300 ms it would
  // turn about 4 rad.
  EmulatorThread emu(config_, stand_, {}, /*lockstep=*/false);
  BusManager bus(config_, model_);
  ASSERT_TRUE(bus.sendSpecialToAll(SpecialFrame::kEnterMotorMode).empty());
  std::array<MotorCommand, kNumJoints> limp{};
  auto push = limp;
  push[0].t_ff = 2.0;
  ASSERT_EQ(bus.exchange(push).replies, kNumJoints);
  const double p0 = bus.link(0).last_reply.position;
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  ASSERT_EQ(bus.exchange(limp).replies, kNumJoints);
  const double moved = std::abs(bus.link(0).last_reply.position - p0);
  EXPECT_GT(moved, 0.05) << "the command never drove the motor";
  EXPECT_LT(moved, 1.2) << "the firmware kept driving after its 25 ms timeout";
  emu.stop();
  EXPECT_GT(emu.emulator().stats().timeouts, 0u);
}

TEST_F(CanGuest, RealTimeEmulatorLetsALateFrameActOnlyFromItsHandling) {
  // The emulator's thread starved (a loaded machine): a 2 Nm command on FR ab/ad waits 20 ms in the socket before
  // spinOnce handles it. The plant runs those 20 ms under the command it had (limp, 0 Nm) and the 2 Nm only from
  // the handling on; acting on the instants before would already spin the joint up to 2 Nm x 20 ms / 0.02 kg m^2
  // = 2 rad/s at the handling. No emulator thread: this test is the one calling spinOnce.
  RigidJointPlant plant(stand_);
  EmulatorOptions options;
  options.lockstep = false;
  MotorEmulator emu(config_, &plant, options);
  const MotorSlot& motor = config_.motors[0];
  CanSocket bus(config_.bus_interfaces[motor.bus]);
  auto send = [&](const CommandPayload& p) { ASSERT_TRUE(bus.send(motor.motor_id, p.data(), kCommandLength)); };
  auto spinFor = [&](std::chrono::milliseconds span) {
    const auto end = Clock::now() + span;
    while (Clock::now() < end) emu.spinOnce(std::chrono::milliseconds(1));
  };
  MotorCommand push;
  push.t_ff = 2.0;
  send(specialFramePayload(SpecialFrame::kEnterMotorMode));
  send(encodeCommand(MotorCommand{}, motor.ranges));
  spinFor(std::chrono::milliseconds(5));
  ASSERT_TRUE(emu.firmware(0).motorMode());
  ASSERT_LT(std::abs(plant.qd()[0]), 0.05);  // limp: only the 12-bit torque code's offset from 0 Nm acts
  const double plant_at_send = plant.time();  // spinFor stepped the plant to within a control period of now
  send(encodeCommand(push, motor.ranges));
  std::this_thread::sleep_for(std::chrono::milliseconds(20));
  emu.spinOnce(std::chrono::nanoseconds(0));  // steps to now under 0 Nm, then handles the 2 Nm frame
  // The 2 Nm may act from its handling on, at least 20 ms after the send, less one control period of plant
  // lag: 100 rad/s^2 for at most (plant time now - plant_at_send - 0.019) s. A guest starved inside spinOnce
  // (TCG on a loaded host) stretches that span and the bound with it; acting from the send adds 1.9 rad/s.
  const double accel = 2.0 / 0.02;
  const double after_handling = std::max(0.0, plant.time() - plant_at_send - 0.019);
  EXPECT_LT(std::abs(plant.qd()[0]), accel * after_handling + 0.3)
      << "the late frame drove plant instants before it was handled (plant ran " << plant.time() - plant_at_send
      << " s since the send)";
  spinFor(std::chrono::milliseconds(10));     // about 1 rad/s after 10 ms of 2 Nm
  EXPECT_GT(std::abs(plant.qd()[0]), 0.3) << "the frame never drove the motor";
}

TEST_F(CanGuest, SetZeroMakesTheMotorReadZeroHere) {
  EmulatorThread emu(config_, stand_);
  BusManager bus(config_, model_);
  ASSERT_TRUE(bus.sendSpecialToAll(SpecialFrame::kEnterMotorMode).empty());
  ASSERT_TRUE(bus.sendSpecialToAll(SpecialFrame::kSetZero).empty());
  bus.exchange(holdCommands(stand_, 0.0, 0.0));
  for (int m = 0; m < kNumJoints; ++m) EXPECT_NEAR(bus.link(m).last_reply.position, 0.0, 1e-3) << m;
}

TEST_F(CanGuest, SilentMotorIsDetectedWithinBoundedTime) {
  FaultPlan faults;
  faults.silent_motor = kFL * 3 + kHip;
  faults.silent_after_ticks = 20;
  EmulatorThread emu(config_, stand_, faults);
  BusManager bus(config_, model_);
  ASSERT_TRUE(bus.sendSpecialToAll(SpecialFrame::kEnterMotorMode).empty());
  int detected_at = -1, first_missing = -1;
  Clock::time_point silent_since{};
  double detection_s = 0;
  for (int t = 0; t < 60 && detected_at < 0; ++t) {
    const TickReport r = bus.exchange(holdCommands(stand_));
    if (!r.missing.empty() && first_missing < 0) {
      first_missing = t;
      silent_since = Clock::now() - r.round_trip;
      ASSERT_EQ(r.missing.size(), 1u);
      EXPECT_EQ(r.missing[0], faults.silent_motor);
    }
    if (!bus.motorsOk()) {
      detected_at = t;
      detection_s = std::chrono::duration<double>(Clock::now() - silent_since).count();
    }
  }
  ASSERT_GE(first_missing, 0) << "the motor never went silent";
  ASSERT_GE(detected_at, 0) << "a silent motor was never detected";
  EXPECT_EQ(detected_at - first_missing + 1, config_.timing.missed_ticks_to_fault);
  // Each silent tick costs at most one reply deadline (plus scheduling slack of the emulated machine).
  EXPECT_LT(detection_s, config_.timing.missed_ticks_to_fault * config_.timing.reply_deadline_s + 1.0);
  const auto problems = bus.problems();
  ASSERT_EQ(problems.size(), 1u + kNumLegs);  // the lost link, then what each bus refused
  EXPECT_NE(problems[0].find("FL hip"), std::string::npos) << problems[0];
  EXPECT_NE(problems[0].find("link lost"), std::string::npos) << problems[0];
  // The other 11 keep answering.
  for (int m = 0; m < kNumJoints; ++m) {
    if (m != faults.silent_motor) {
      EXPECT_TRUE(bus.link(m).link_ok) << m;
    }
  }
}

TEST_F(CanGuest, GarbageWrongLengthUnknownIdsAndOutOfRangeAreDroppedAndCounted) {
  FaultPlan faults;
  faults.garbage_every_ticks = 2;
  EmulatorThread emu(config_, stand_, faults);
  BusManager bus(config_, model_);
  ASSERT_TRUE(bus.sendSpecialToAll(SpecialFrame::kEnterMotorMode).empty());
  for (int t = 0; t < 40; ++t) {
    const TickReport r = bus.exchange(holdCommands(stand_));
    EXPECT_EQ(r.replies, kNumJoints) << "tick " << t;
  }
  EXPECT_TRUE(bus.motorsOk());
  emu.stop();
  bus.poll();  // the last tick's garbage
  const EmulatorStats& sent = emu.emulator().stats();
  ASSERT_EQ(sent.send_failures, 0u);
  ASSERT_GE(sent.garbage_sent, 19u);  // every second of 40 ticks (the 40th step may follow the last exchange)
  for (int b = 0; b < kNumLegs; ++b) {
    // Every injected frame was refused under its own heading, none was taken as a reply.
    const BusCounters& c = bus.bus(b).counters;
    EXPECT_EQ(c.wrong_length, sent.garbage_sent) << "bus " << b;
    EXPECT_EQ(c.unknown_motor, sent.garbage_sent) << "bus " << b;
    EXPECT_EQ(c.implausible, sent.garbage_sent) << "bus " << b;
    EXPECT_EQ(c.late_replies, 0u) << "bus " << b;
  }
  // The out-of-range knee replies never reached the state: every knee still reads its stand angle.
  for (int leg = 0; leg < kNumLegs; ++leg) {
    const int m = leg * 3 + kKnee;
    EXPECT_NEAR(toJoint(config_.motors[m].map, bus.link(m).last_reply).q, stand_[m], 0.05) << legName(leg);
  }
}

TEST_F(CanGuest, ClampedCommandsAreCounted) {
  EmulatorThread emu(config_, stand_);
  BusManager bus(config_, model_);
  ASSERT_TRUE(bus.sendSpecialToAll(SpecialFrame::kEnterMotorMode).empty());
  auto c = holdCommands(stand_);
  c[0].t_ff = 100.0;  // beyond +-24 Nm
  c[5].kp = 900.0;    // beyond 500
  bus.exchange(c);
  EXPECT_EQ(bus.bus(0).counters.commands_clamped, 1u);
  EXPECT_EQ(bus.bus(1).counters.commands_clamped, 1u);
  EXPECT_EQ(bus.bus(2).counters.commands_clamped, 0u);
}

TEST_F(CanGuest, WrongIdRepliesAreUnknownAndTheMotorIsLost) {
  FaultPlan faults;
  faults.wrong_id_motor = kRR * 3 + kHip;
  EmulatorThread emu(config_, stand_, faults);
  BusManager bus(config_, model_);
  const std::vector<int> missing = bus.sendSpecialToAll(SpecialFrame::kEnterMotorMode);
  ASSERT_EQ(missing.size(), 1u);
  EXPECT_EQ(missing[0], faults.wrong_id_motor);
  EXPECT_GT(bus.bus(kRR).counters.unknown_motor, 0u);
  EXPECT_FALSE(bus.motorsOk());
}

TEST_F(CanGuest, LateRepliesAreCountedAndCostTheLink) {
  CanConfig strict = config_;
  strict.timing.reply_deadline_s = 0.05;
  strict.timing.special_frame_timeout_s = 0.5;  // enable still works; only the per-tick deadline is missed
  FaultPlan faults;
  faults.late_motor = 0;
  faults.late_delay_s = 2.5 * strict.timing.reply_deadline_s;
  EmulatorThread emu(strict, stand_, faults);
  BusManager bus(strict, model_);
  ASSERT_TRUE(bus.sendSpecialToAll(SpecialFrame::kEnterMotorMode).empty());
  // Ticks spaced like a real loop whose period exceeds the reply deadline: a late reply lands between ticks.
  // (One landing inside the next tick's window cannot be told from that tick's reply: the protocol has no
  // sequence number; docs/can-wiring.md.)
  for (int t = 0; t < 6; ++t) {
    bus.exchange(holdCommands(stand_));
    std::this_thread::sleep_for(std::chrono::duration<double>(2 * strict.timing.reply_deadline_s));
  }
  EXPECT_GE(bus.bus(0).counters.late_replies, 4u);
  EXPECT_FALSE(bus.link(0).link_ok);
  EXPECT_FALSE(bus.motorsOk());
}

TEST_F(CanGuest, BusOffErrorFrameIsReported) {
  FaultPlan faults;
  faults.bus_off_at_tick = 5;
  EmulatorThread emu(config_, stand_, faults);
  BusManager bus(config_, model_);
  ASSERT_TRUE(bus.sendSpecialToAll(SpecialFrame::kEnterMotorMode).empty());
  for (int t = 0; t < 10; ++t) bus.exchange(holdCommands(stand_));
  bus.poll();
  EXPECT_TRUE(bus.bus(0).bus_off);
  EXPECT_EQ(bus.bus(0).counters.bus_off_events, 1u);
  EXPECT_EQ(bus.bus(1).counters.error_frames, 0u);
  EXPECT_FALSE(bus.motorsOk());
  const auto problems = bus.problems();
  ASSERT_FALSE(problems.empty());
  EXPECT_NE(problems[0].find("vcan0: bus-off"), std::string::npos) << problems[0];
}

TEST_F(CanGuest, ADownedBusIsLatchedAsASocketFaultWhileTheOtherBusesGoOn) {
  EmulatorThread emu(config_, stand_);
  BusManager bus(config_, model_);
  ASSERT_TRUE(bus.sendSpecialToAll(SpecialFrame::kEnterMotorMode).empty());
  for (int t = 0; t < 5; ++t) bus.exchange(holdCommands(stand_));
  ASSERT_TRUE(bus.motorsOk());
  {
    InterfaceDown down(config_.bus_interfaces[kRR]);
    ASSERT_TRUE(down.ok()) << "ip link set " << config_.bus_interfaces[kRR] << " down failed";
    TickReport r;
    ASSERT_NO_THROW(r = bus.exchange(holdCommands(stand_)));
    EXPECT_TRUE(bus.bus(kRR).socket_failed);
    EXPECT_GT(bus.bus(kRR).counters.socket_errors, 0u);
    EXPECT_FALSE(bus.motorsOk());
    const auto problems = bus.problems();
    ASSERT_FALSE(problems.empty());
    EXPECT_NE(problems[0].find(config_.bus_interfaces[kRR] + ": socket error"), std::string::npos) << problems[0];
    // The other nine motors were commanded and answered; only the downed bus's three are missing.
    EXPECT_EQ(r.replies, 9);
    for (int m : r.missing) EXPECT_EQ(m / kJointsPerLeg, kRR) << m;
    // The shutdown reaches every motor of the other buses.
    std::vector<int> unanswered;
    ASSERT_NO_THROW(unanswered = bus.sendSpecialToAll(SpecialFrame::kExitMotorMode));
    EXPECT_EQ(unanswered.size(), 3u);
    for (int m : unanswered) EXPECT_EQ(m / kJointsPerLeg, kRR) << m;
  }
  emu.stop();
  for (int m = 0; m < kNumJoints; ++m) {
    EXPECT_EQ(emu.emulator().firmware(m).motorMode(), m / kJointsPerLeg == kRR) << m;
  }
  EXPECT_GT(emu.emulator().stats().socket_errors, 0u);  // the emulator's side of vcan2 failed too, and served on
}

TEST_F(CanGuest, IsolatedDroppedRepliesAreMissedWithoutLosingTheLink) {
  FaultPlan faults;
  faults.drop_probability = 0.03;
  faults.seed = 11;
  EmulatorThread emu(config_, stand_, faults);
  BusManager bus(config_, model_);
  ASSERT_TRUE(bus.sendSpecialToAll(SpecialFrame::kEnterMotorMode).empty());
  uint64_t missed = 0;
  for (int t = 0; t < 50; ++t) missed += bus.exchange(holdCommands(stand_)).missing.size();
  EXPECT_GT(missed, 0u);
  EXPECT_TRUE(bus.motorsOk());
}

TEST_F(CanGuest, BridgeRefusesToStartWithoutMotors) {
  try {
    makeCanBridge(model_, kVcanConfig);
    FAIL() << "a bridge started with no motor answering";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("12 motor(s) did not answer"), std::string::npos) << e.what();
  }
}

TEST_F(CanGuest, BridgeRefusesToStartWithoutImuAndLeavesTheMotorsDisabled) {
  CanConfig no_imu = config_;
  no_imu.imu.enabled = false;  // the emulator publishes no body state
  EmulatorThread emu(no_imu, stand_);
  try {
    makeCanBridge(model_, kVcanConfig);
    FAIL() << "a bridge started without an IMU";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("no IMU sample on vcan4"), std::string::npos) << e.what();
  }
  emu.stop();
  EXPECT_FALSE(emu.emulator().anyMotorMode()) << "motors must be disabled again when the start fails";
  EXPECT_TRUE(emu.emulator().allExited());
}

TEST_F(CanGuest, BridgeTurnsANonFiniteJointCommandIntoDamping) {
  // A NaN position target passed through would encode as the bottom of the range (-12.5 rad) and, with
  // kp = 30, drive the knee into its torque limit. The bridge sends damping only for that joint instead: the
  // firmware's reply (its torque at the instant of the command) reads about zero.
  EmulatorThread emu(config_, stand_);
  auto bridge = makeCanBridge(model_, kVcanConfig);
  JointCommands c;
  c.q_des = stand_;
  c.kp.fill(30);
  c.kd.fill(1);
  c.q_des[kFL * 3 + kKnee] = std::nan("");
  bridge->write(c);
  bridge->advance(0.001);
  RobotSensors s;
  ASSERT_TRUE(bridge->read(&s));
  EXPECT_LT(std::abs(s.tau_est[kFL * 3 + kKnee]), 0.5);
  // The same command with a finite far target does reach the limit: the check above can fail.
  c.q_des[kFL * 3 + kKnee] = stand_[kFL * 3 + kKnee] + 2.0;
  bridge->write(c);
  ASSERT_TRUE(bridge->read(&s));
  EXPECT_GT(std::abs(s.tau_est[kFL * 3 + kKnee]), 20.0);
}

namespace {
// The vcan config with timing.realtime on, written to the test's temp dir; empty if the shipped file changed shape.
std::string realtimeVcanConfig(const std::string& name) {
  std::ifstream in(kVcanConfig);
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const std::string from = "realtime: false";
  const auto at = text.find(from);
  if (at == std::string::npos) return "";
  text.replace(at, from.size(), "realtime: true");
  const std::string path = ::testing::TempDir() + "/" + name;
  std::ofstream(path) << text;
  return path;
}
}  // namespace

TEST_F(CanGuest, RealTimeBridgeKeepsTheAbsoluteTickAndWallTimeAcrossAnOverrun) {
  // timing.realtime: advance() sleeps to the next absolute tick, so 50 ticks of 4 ms take at least 196 ms. One
  // tick overruns by 30 ms (a stalled controller): the robot did not wait, so the clock the controller reads (the
  // plan's time) moves on by the overrun instead of one period, and never runs ahead of the wall.
  const std::string path = realtimeVcanConfig("can_vcan_realtime.yaml");
  ASSERT_FALSE(path.empty());
  EmulatorThread emu(config_, stand_);
  const auto start = Clock::now();  // before the bridge: its tick grid starts in its constructor
  auto bridge = makeCanBridge(model_, path);
  JointCommands c;
  c.q_des = stand_;
  RobotSensors s;
  for (int t = 0; t < 50; ++t) {
    ASSERT_TRUE(bridge->read(&s));
    bridge->write(c);
    if (t == 25) std::this_thread::sleep_for(std::chrono::milliseconds(30));
    bridge->advance(0.004);
  }
  const double wall = std::chrono::duration<double>(Clock::now() - start).count();
  EXPECT_GE(wall, 0.196 + 0.030);
  EXPECT_GE(s.time, 49 * 0.004 + 0.026) << "the clock counted ticks through the overrun";
  EXPECT_LE(s.time, wall + 1e-3) << "the clock ran ahead of the wall";
}

TEST_F(CanGuest, BridgeReadsJointsAndImuAndFailsOnASilentMotor) {
  FaultPlan faults;
  faults.silent_motor = kRL * 3 + kKnee;
  faults.silent_after_ticks = 30;
  EmulatorThread emu(config_, stand_, faults);
  {
    auto bridge = makeCanBridge(model_, kVcanConfig);
    EXPECT_EQ(bridge->name(), "can");
    RobotSensors s;
    ASSERT_TRUE(bridge->read(&s));
    EXPECT_TRUE(s.motors_ok);
    for (int m = 0; m < kNumJoints; ++m) EXPECT_NEAR(s.q[m], stand_[m], 1e-3) << m;
    EXPECT_LT(s.orientation.angularDistance(Quat::Identity()), 1e-3);
    EXPECT_NEAR(s.accel_B.z(), 9.81, 0.01);
    JointCommands c;
    c.q_des = stand_;
    c.kp.fill(30);
    c.kd.fill(1);
    int failed_at = -1;
    for (int t = 0; t < 60; ++t) {
      bridge->write(c);
      bridge->advance(0.001);
      if (!bridge->read(&s)) {
        failed_at = t;
        break;
      }
    }
    ASSERT_GE(failed_at, 0);
    EXPECT_FALSE(s.motors_ok);
    EXPECT_LE(failed_at, 30 + config_.timing.missed_ticks_to_fault + 1);
    EXPECT_NEAR(s.time, 0.001 * (failed_at + 1), 1e-9);
  }  // the bridge exits motor mode
  emu.stop();
  for (int m = 0; m < kNumJoints; ++m) {
    if (m != faults.silent_motor) {
      EXPECT_FALSE(emu.emulator().firmware(m).motorMode()) << m;
    }
  }
}

#ifdef JUMP_HAVE_FSM
// The controller is in Damping with a fault named and damping commands: no stiffness, some damping, every joint.
void expectDampingOnEveryJoint(const fsm::JumpController& ctrl) {
  const fsm::JumpStatus st = ctrl.status();
  EXPECT_EQ(st.state, fsm::FsmStateName::kDamping);
  EXPECT_FALSE(st.fault.empty());
  const JointCommands& jc = ctrl.data().jointCommands;
  for (int m = 0; m < kNumJoints; ++m) {
    EXPECT_DOUBLE_EQ(jc.kp[m], 0.0) << m;
    EXPECT_GT(jc.kd[m], 0.0) << m;
  }
}

// The shipped controller over the CAN bridge (enabled on construction, disabled on destruction).
struct ControllerOverCan {
  explicit ControllerOverCan(const RobotModel& model)
      : config(fsm::loadControllerConfig(fsm::defaultControllerConfigPath())),
        ctrl(model, config, nullptr),
        bridge(makeCanBridge(model, kVcanConfig)) {}
  // StandUp for 150 ticks; the robot must not be damping after it.
  void standUp() {
    std::string why;
    ASSERT_TRUE(ctrl.requestControlMode(fsm::ControlMode::kStandUp, &why)) << why;
    fsm::runControlLoop(*bridge, ctrl, ctrl.dt(), 150);
    ASSERT_NE(ctrl.status().state, fsm::FsmStateName::kDamping) << ctrl.status().fault;
  }
  fsm::ControllerConfig config;
  fsm::JumpController ctrl;
  std::unique_ptr<RobotBridge> bridge;
};

TEST_F(CanGuest, ControllerOverCanGoesToDampingWhenAMotorFallsSilent) {
  FaultPlan faults;
  faults.silent_motor = kFR * 3 + kAbad;
  faults.silent_after_ticks = 200;
  EmulatorThread emu(config_, model_.standJointVector(), faults);
  {
    ControllerOverCan c(model_);
    c.standUp();
    fsm::runControlLoop(*c.bridge, c.ctrl, c.ctrl.dt(), 100);
    expectDampingOnEveryJoint(c.ctrl);
  }
  emu.stop();
}

TEST_F(CanGuest, ControllerOverCanDampsAndDisablesTheOtherBusesWhenABusGoesDown) {
  EmulatorThread emu(config_, model_.standJointVector());
  ControllerOverCan c(model_);
  c.standUp();
  {
    InterfaceDown down(config_.bus_interfaces[kRR]);
    ASSERT_TRUE(down.ok());
    // Unless the bus manager latches socket errors, the ENETDOWN of the first write leaves the loop as an
    // exception: no damping, and the destructor's exit-motor-mode stops at the first failing motor.
    ASSERT_NO_THROW(fsm::runControlLoop(*c.bridge, c.ctrl, c.ctrl.dt(), 20));
    expectDampingOnEveryJoint(c.ctrl);
    c.bridge.reset();  // exit-motor-mode while the bus is still down
  }
  emu.stop();
  for (int m = 0; m < kNumJoints; ++m) {
    if (m / kJointsPerLeg == kRR) continue;  // unreachable: on the robot their firmware timeout makes them limp
    EXPECT_FALSE(emu.emulator().firmware(m).motorMode()) << m;
  }
}
#endif
