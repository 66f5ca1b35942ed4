// The FSM's allowed and refused transitions, and every fault path into Damping.
#include <gtest/gtest.h>

#include <limits>

#include "fsm_test_support.h"

namespace jump::fsm {
namespace {
using namespace jump::fsm::testing;

struct Rig {
  Rig() : bridge(robot()), ctrl(robot(), defaultConfig(), &syntheticLibrary()) {}
  void run(double s) { runFor(bridge, ctrl, s); }
  FsmStateName state() const { return ctrl.status().state; }
  TestRobotBridge bridge;
  JumpController ctrl;
  std::string why;
};

TEST(FsmTransitions, StartsPassiveWithZeroTorque) {
  Rig r;
  r.run(0.05);
  EXPECT_EQ(r.state(), FsmStateName::kPassive);
  for (int i = 0; i < kNumJoints; ++i) {
    EXPECT_EQ(r.bridge.lastCommands().kp[i], 0.0);
    EXPECT_EQ(r.bridge.lastCommands().kd[i], 0.0);
    EXPECT_EQ(r.bridge.lastCommands().tau_ff[i], 0.0);
  }
}

TEST(FsmTransitions, PassiveRefusesBalanceStandAndJumpMode) {
  Rig r;
  EXPECT_FALSE(r.ctrl.requestControlMode(ControlMode::kBalanceStand, &r.why));
  EXPECT_NE(r.why.find("stand up first"), std::string::npos) << r.why;
  EXPECT_FALSE(r.ctrl.requestControlMode(ControlMode::kJump, &r.why));
  EXPECT_NE(r.why.find("jump command"), std::string::npos) << r.why;
  r.run(0.05);
  EXPECT_EQ(r.state(), FsmStateName::kPassive);
  EXPECT_EQ(r.ctrl.status().control_mode, ControlMode::kPassive);
}

TEST(FsmTransitions, StandUpHandsOverToBalanceStandByItself) {
  Rig r;
  ASSERT_TRUE(r.ctrl.requestControlMode(ControlMode::kStandUp, &r.why)) << r.why;
  r.run(0.1);
  EXPECT_EQ(r.state(), FsmStateName::kStandUp);
  EXPECT_FALSE(r.ctrl.requestControlMode(ControlMode::kBalanceStand, &r.why)) << "stand-up in progress";
  r.run(1.2);
  EXPECT_EQ(r.state(), FsmStateName::kBalanceStand);
  EXPECT_EQ(r.ctrl.status().control_mode, ControlMode::kBalanceStand);
  r.run(0.5);
  EXPECT_TRUE(r.ctrl.status().standing);
  EXPECT_NEAR(r.bridge.bodyPositionW().z(), robot().standHeight(), 0.02);
  EXPECT_EQ(r.bridge.feetInContact(), 4);
  EXPECT_FALSE(r.bridge.trunkTouching());
}

TEST(FsmTransitions, BalanceStandAllowsPassiveStandUpAndDamping) {
  Rig r;
  ASSERT_TRUE(standUp(r.bridge, r.ctrl));
  EXPECT_TRUE(r.ctrl.requestControlMode(ControlMode::kStandUp, &r.why)) << r.why;
  r.run(0.01);
  EXPECT_EQ(r.state(), FsmStateName::kStandUp);
  r.run(1.5);
  EXPECT_EQ(r.state(), FsmStateName::kBalanceStand);
  EXPECT_TRUE(r.ctrl.requestControlMode(ControlMode::kPassive, &r.why)) << r.why;
  r.run(0.01);
  EXPECT_EQ(r.state(), FsmStateName::kPassive);
}

// Before the push (blend) a stop damps at once; stops during the push, flight and landing: StopDuringJump below.
TEST(FsmTransitions, JumpRefusesOtherModesAndAStopBeforeThePushDampsAtOnce) {
  Rig r;
  ASSERT_TRUE(standUp(r.bridge, r.ctrl));
  ASSERT_TRUE(r.ctrl.requestJump(frontJump(0.2), 1, &r.why)) << r.why;
  r.run(0.1);
  ASSERT_EQ(r.state(), FsmStateName::kJump);
  EXPECT_FALSE(r.ctrl.requestControlMode(ControlMode::kBalanceStand, &r.why));
  EXPECT_FALSE(r.ctrl.requestControlMode(ControlMode::kStandUp, &r.why));
  EXPECT_NE(r.why.find("jump in progress"), std::string::npos) << r.why;
  r.run(0.01);
  EXPECT_EQ(r.state(), FsmStateName::kJump);
  EXPECT_TRUE(r.ctrl.requestControlMode(ControlMode::kDamping, &r.why)) << r.why;
  r.run(0.01);
  EXPECT_EQ(r.state(), FsmStateName::kDamping);
  EXPECT_EQ(r.ctrl.status().operating_mode, OperatingMode::kEStop);
  EXPECT_EQ(r.ctrl.status().fault, "e-stop requested");
}

// A stop asked for during the jump (passive or damping) in each stage: PASSIVE is never entered from the jump
// state. Before the push it damps at once; from the push on it is latched (reported in the status), the jump
// lands and settles, then the FSM goes to DAMPING.
struct StopCase {
  const char* name;
  JumpStage stage;
  ControlMode mode;
};
class StopDuringJump : public ::testing::TestWithParam<StopCase> {};

TEST_P(StopDuringJump, PassiveIsNeverEnteredFromTheJumpState) {
  const StopCase& c = GetParam();
  Rig r;
  ASSERT_TRUE(standUp(r.bridge, r.ctrl));
  ASSERT_TRUE(r.ctrl.requestJump(frontJump(0.2), 1, &r.why)) << r.why;
  const double dt = r.ctrl.dt();
  int ticks = 0;
  for (; ticks < 3000 && r.ctrl.status().stage != c.stage; ++ticks) runControlLoop(r.bridge, r.ctrl, dt, 1);
  ASSERT_EQ(r.ctrl.status().stage, c.stage) << "stage never reached";
  ASSERT_EQ(r.ctrl.status().state, FsmStateName::kJump);
  ASSERT_TRUE(r.ctrl.requestControlMode(c.mode, &r.why)) << r.why;
  const bool latched = c.stage != JumpStage::kBlend;
  bool left_jump = false;
  for (int i = 0; i < 4000; ++i) {
    runControlLoop(r.bridge, r.ctrl, dt, 1);
    const JumpStatus s = r.ctrl.status();
    ASSERT_NE(s.state, FsmStateName::kPassive) << "tick " << i << " after the stop; fault " << s.fault << " mode " << static_cast<int>(s.control_mode);
    if (s.state == FsmStateName::kJump) {
      ASSERT_TRUE(latched) << "a stop before the push damps at once";
      EXPECT_EQ(s.stop_latched, controlModeName(c.mode));
    } else if (!left_jump) {
      left_jump = true;
      EXPECT_EQ(s.state, FsmStateName::kDamping) << "the jump state hands a stop over to damping";
    }
  }
  const JumpStatus s = r.ctrl.status();
  ASSERT_TRUE(left_jump);
  EXPECT_EQ(s.state, FsmStateName::kDamping);
  EXPECT_EQ(s.operating_mode, OperatingMode::kEStop);
  EXPECT_TRUE(s.stop_latched.empty());
  EXPECT_EQ(s.jumps_completed, latched ? 1u : 0u) << "a latched stop lets the jump land and settle";
  EXPECT_EQ(s.fault.find("held until the landing ended") != std::string::npos, latched) << s.fault;
  // Passive only from damping, on a further request.
  ASSERT_TRUE(r.ctrl.requestControlMode(ControlMode::kPassive, &r.why)) << r.why;
  r.run(0.01);
  EXPECT_EQ(r.state(), FsmStateName::kPassive);
}

INSTANTIATE_TEST_SUITE_P(
    Stages, StopDuringJump,
    ::testing::Values(StopCase{"blend_passive", JumpStage::kBlend, ControlMode::kPassive},
                      StopCase{"stance_passive", JumpStage::kStance, ControlMode::kPassive},
                      StopCase{"flight_passive", JumpStage::kFlight, ControlMode::kPassive},
                      StopCase{"landing_passive", JumpStage::kLanding, ControlMode::kPassive},
                      StopCase{"stance_damping", JumpStage::kStance, ControlMode::kDamping},
                      StopCase{"flight_damping", JumpStage::kFlight, ControlMode::kDamping}),
    [](const ::testing::TestParamInfo<StopCase>& i) { return std::string(i.param.name); });

// A fault while a stop is latched is not held: damping at once.
TEST(FsmTransitions, FaultWhileAStopIsLatchedDampsAtOnce) {
  Rig r;
  ASSERT_TRUE(standUp(r.bridge, r.ctrl));
  ASSERT_TRUE(r.ctrl.requestJump(frontJump(0.2), 1, &r.why)) << r.why;
  for (int i = 0; i < 3000 && r.ctrl.status().stage != JumpStage::kFlight; ++i) runControlLoop(r.bridge, r.ctrl, r.ctrl.dt(), 1);
  ASSERT_EQ(r.ctrl.status().stage, JumpStage::kFlight);
  ASSERT_TRUE(r.ctrl.requestControlMode(ControlMode::kPassive, &r.why));
  runControlLoop(r.bridge, r.ctrl, r.ctrl.dt(), 1);
  ASSERT_EQ(r.ctrl.status().stop_latched, "passive");
  r.bridge.setMotorsOk(false);
  runControlLoop(r.bridge, r.ctrl, r.ctrl.dt(), 1);
  EXPECT_EQ(r.state(), FsmStateName::kDamping);
  EXPECT_EQ(r.ctrl.status().fault, "motors not ok");
  EXPECT_TRUE(r.ctrl.status().stop_latched.empty());
}

TEST(FsmTransitions, DampingIsLeftOnlyToPassive) {
  Rig r;
  ASSERT_TRUE(r.ctrl.requestControlMode(ControlMode::kDamping, &r.why));
  r.run(0.01);
  ASSERT_EQ(r.state(), FsmStateName::kDamping);
  for (int i = 0; i < kNumJoints; ++i) {
    EXPECT_EQ(r.bridge.lastCommands().kp[i], 0.0);
    EXPECT_EQ(r.bridge.lastCommands().tau_ff[i], 0.0);
    EXPECT_GT(r.bridge.lastCommands().kd[i], 0.0);
  }
  EXPECT_FALSE(r.ctrl.requestControlMode(ControlMode::kStandUp, &r.why));
  EXPECT_NE(r.why.find("passive first"), std::string::npos) << r.why;
  EXPECT_FALSE(r.ctrl.requestControlMode(ControlMode::kBalanceStand, &r.why));
  ASSERT_TRUE(r.ctrl.requestControlMode(ControlMode::kPassive, &r.why));
  r.run(0.01);
  EXPECT_EQ(r.state(), FsmStateName::kPassive);
  EXPECT_EQ(r.ctrl.status().operating_mode, OperatingMode::kNormal);
  EXPECT_TRUE(r.ctrl.status().fault.empty());
  EXPECT_TRUE(r.ctrl.requestControlMode(ControlMode::kStandUp, &r.why)) << r.why;
}

// Every fault of the back end or the sensors sends a standing robot to Damping, with the reason.
struct FaultCase {
  const char* name;
  void (*inject)(TestRobotBridge&);
  const char* fault;
};

class FaultToDamping : public ::testing::TestWithParam<FaultCase> {};

TEST_P(FaultToDamping, StandingRobotGoesToDamping) {
  Rig r;
  ASSERT_TRUE(standUp(r.bridge, r.ctrl));
  GetParam().inject(r.bridge);
  r.run(0.002);
  const JumpStatus s = r.ctrl.status();
  EXPECT_EQ(s.state, FsmStateName::kDamping);
  EXPECT_EQ(s.operating_mode, OperatingMode::kEStop);
  EXPECT_EQ(s.fault, GetParam().fault);
  for (int i = 0; i < kNumJoints; ++i) {
    EXPECT_EQ(r.bridge.lastCommands().kp[i], 0.0);
    EXPECT_EQ(r.bridge.lastCommands().tau_ff[i], 0.0);
  }
  // A jump request is refused while in Damping, and changes nothing.
  EXPECT_FALSE(r.ctrl.requestJump(frontJump(0.2), 7, &r.why));
  r.run(0.01);
  EXPECT_EQ(r.ctrl.status().state, FsmStateName::kDamping);
}

INSTANTIATE_TEST_SUITE_P(
    Faults, FaultToDamping,
    ::testing::Values(
        FaultCase{"read_failed", [](TestRobotBridge& b) { b.setReadFails(true); }, "back end read failed"},
        FaultCase{"motors_not_ok", [](TestRobotBridge& b) { b.setMotorsOk(false); }, "motors not ok"},
        FaultCase{"nan_sensor", [](TestRobotBridge& b) { b.setSensorNan(true); }, "joint sensor not finite"},
        FaultCase{"tilted", [](TestRobotBridge& b) { b.forceOrientation(true, Quat(Eigen::AngleAxisd(1.0, Vec3::UnitY()))); },
                  "attitude outside the safe range (no rotation planned)"}),
    [](const ::testing::TestParamInfo<FaultCase>& i) { return std::string(i.param.name); });

TEST(FsmTransitions, FaultDuringJumpGoesToDamping) {
  Rig r;
  ASSERT_TRUE(standUp(r.bridge, r.ctrl));
  ASSERT_TRUE(r.ctrl.requestJump(frontJump(0.2), 1, &r.why)) << r.why;
  r.run(0.35);
  ASSERT_EQ(r.state(), FsmStateName::kJump);
  r.bridge.setMotorsOk(false);
  r.run(0.002);
  EXPECT_EQ(r.state(), FsmStateName::kDamping);
  EXPECT_EQ(r.ctrl.status().fault, "motors not ok");
}

TEST(FsmTransitions, NonRotatingJumpTiltedInFlightGoesToDamping) {
  Rig r;
  ASSERT_TRUE(standUp(r.bridge, r.ctrl));
  ASSERT_TRUE(r.ctrl.requestJump(frontJump(0.2), 1, &r.why)) << r.why;
  // 0.3 s blend + 0.15 s push: in flight at 0.5 s.
  r.run(0.5);
  ASSERT_EQ(r.ctrl.status().stage, JumpStage::kFlight);
  r.bridge.forceOrientation(true, Quat(Eigen::AngleAxisd(1.0, Vec3::UnitX())));
  r.run(0.002);
  EXPECT_EQ(r.state(), FsmStateName::kDamping);
  EXPECT_EQ(r.ctrl.status().fault, "attitude outside the safe range in flight (no rotation planned)");
}

TEST(FsmTransitions, JointCommandsStayInsideLimits) {
  Rig r;
  ASSERT_TRUE(standUp(r.bridge, r.ctrl));
  ASSERT_TRUE(r.ctrl.requestJump(frontJump(0.3), 1, &r.why)) << r.why;
  const RobotModel& m = robot();
  for (int k = 0; k < 2000; ++k) {
    r.run(0.001);
    const JointCommands& c = r.bridge.lastCommands();
    for (int i = 0; i < kNumJoints; ++i) {
      const int j = i % 3;
      ASSERT_GE(c.q_des[i], m.q_min[j]);
      ASSERT_LE(c.q_des[i], m.q_max[j]);
      ASSERT_LE(std::abs(c.tau_ff[i]), m.tau_max[j]);
      ASSERT_LE(std::abs(r.ctrl.data().tauCommandEstimate[i]), m.tau_max[j]);
    }
  }
  EXPECT_EQ(r.ctrl.status().jumps_completed, 1u) << r.ctrl.status().fault;
}

}  // namespace
}  // namespace jump::fsm
