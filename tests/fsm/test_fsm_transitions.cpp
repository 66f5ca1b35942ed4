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

TEST(FsmTransitions, JumpCanOnlyBeAbortedToPassiveOrDamping) {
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
