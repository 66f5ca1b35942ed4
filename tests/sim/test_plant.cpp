// The plant's physics: it stands under joint PD, falls with g, the bridge applies the motor-driver law.
#include <gtest/gtest.h>

#include <mujoco/mujoco.h>

#include <cmath>

#include "jump_sim/mjcf_builder.h"
#include "jump_sim/mujoco_bridge.h"
#include "jump_sim/mujoco_plant.h"
#include "mujoco_warning_guard.h"

namespace {

using jump::Vec3;

struct SimPlant : ::testing::Test {
  jump::RobotModel robot = jump::loadRobotModel(jump::defaultRobotConfigPath());
  jump::sim::SimConfig config = jump::sim::loadSimConfig(jump::sim::defaultSimConfigPath());

  jump::JointCommands standCommands(double kp, double kd) const {
    jump::JointCommands c;
    c.q_des = robot.standJointVector();
    c.kp.fill(kp);
    c.kd.fill(kd);
    return c;
  }
};

TEST_F(SimPlant, RaisesNoMujocoWarningWhileStanding) {
  jump::sim::MujocoPlant plant(robot, config);
  const jump::JointCommands cmd = standCommands(100, 2);
  for (int i = 0; i < 1000; ++i) ASSERT_TRUE(plant.stepPd(cmd)) << plant.error();
  EXPECT_EQ(plant.warningCount(), 0);
  EXPECT_TRUE(plant.warnings().empty()) << plant.warnings().front();
}

TEST_F(SimPlant, RecordsAndCountsMujocoWarnings) {
  const jump::testing_support::ExpectedMujocoWarnings expected;
  jump::sim::MujocoPlant plant(robot, config);
  // Massless legs without rotor inertia: the joint rows of the mass matrix vanish (MuJoCo's mjWARN_INERTIA).
  mjModel* m = plant.mutableModel();
  const int trunk = mj_name2id(m, mjOBJ_BODY, jump::sim::kTrunkBody);
  ASSERT_GE(trunk, 0);
  for (int b = 1; b < m->nbody; ++b) {
    if (b == trunk || m->body_rootid[b] != trunk) continue;
    m->body_mass[b] = 0;
    for (int i = 0; i < 3; ++i) m->body_inertia[3 * b + i] = 0;
  }
  for (int d = 6; d < m->nv; ++d) m->dof_armature[d] = 0;
  plant.step(jump::JointVector{});
  ASSERT_GE(plant.warningCount(), 1);
  ASSERT_FALSE(plant.warnings().empty());
  EXPECT_NE(plant.warnings().front().find("inertia"), std::string::npos) << plant.warnings().front();
  EXPECT_EQ(expected.raised(), plant.warningCount());  // the process-wide count saw the same
  // A reset keeps what was recorded; the same kind again adds to the count, not to the list.
  const size_t kinds = plant.warnings().size();
  const long count = plant.warningCount();
  plant.resetToStand();
  plant.step(jump::JointVector{});
  EXPECT_GT(plant.warningCount(), count);
  EXPECT_EQ(plant.warnings().size(), kinds);
}

TEST_F(SimPlant, StandsStablyUnderJointPd) {
  jump::sim::MujocoPlant plant(robot, config);
  const jump::JointCommands cmd = standCommands(100, 2);
  for (int i = 0; i < 4000; ++i) ASSERT_TRUE(plant.stepPd(cmd)) << plant.error();  // 2 s
  const jump::sim::PlantState s = plant.state();
  EXPECT_NEAR(s.base_pos_W.z(), robot.standHeight(), 0.02);
  EXPECT_LT(std::abs(s.base_pos_W.x()) + std::abs(s.base_pos_W.y()), 0.01);
  const Vec3 up = s.base_quat * Vec3::UnitZ();
  EXPECT_GT(up.z(), std::cos(0.02));
  EXPECT_LT(s.base_vel_W.norm(), 0.01);
  Vec3 total = Vec3::Zero();
  for (int leg = 0; leg < jump::kNumLegs; ++leg) {
    EXPECT_TRUE(s.foot_contact[leg]) << jump::legName(leg);
    total += s.foot_force_W[leg];
  }
  EXPECT_NEAR(total.z(), robot.mass * robot.gravity, 2.0);  // feet carry the weight, pushing up
  EXPECT_EQ(s.non_foot_contact_count, 0);
  // A resting IMU reads the specific force +g along body z.
  EXPECT_NEAR(s.accel_B.z(), robot.gravity, 0.1);
  EXPECT_LT(s.accel_B.head<2>().norm(), 0.1);
}

TEST_F(SimPlant, WithoutTorqueTheRobotCollapses) {
  // The PD is what holds it up: a limp robot ends with its trunk or knees on the ground.
  jump::sim::MujocoPlant plant(robot, config);
  for (int i = 0; i < 3000; ++i) ASSERT_TRUE(plant.step(jump::JointVector{}));
  EXPECT_LT(plant.state().base_pos_W.z(), robot.standHeight() - 0.08);
}

TEST_F(SimPlant, FreeFallingCentreOfMassFollowsGravity) {
  jump::sim::MujocoPlant plant(robot, config);
  const Vec3 v0(0.4, -0.2, 1.5);
  plant.setState(Vec3(0, 0, 3.0), jump::Quat(Eigen::AngleAxisd(0.3, Vec3::UnitY())), robot.standJointVector(), v0,
                 Vec3(0.5, 2.0, -0.3), jump::JointVector{});
  const jump::sim::PlantState s0 = plant.state();
  const double T = 0.4;
  const int n = static_cast<int>(std::lround(T / plant.timestep()));
  jump::JointCommands hold = standCommands(40, 1);
  for (int i = 0; i < n; ++i) ASSERT_TRUE(plant.stepPd(hold));  // legs may move: the CoM must not care
  const jump::sim::PlantState s = plant.state();
  const Vec3 expected = s0.com_W + s0.com_vel_W * T + 0.5 * T * T * Vec3(0, 0, -robot.gravity);
  EXPECT_LT((s.com_W - expected).norm(), 2e-3) << s.com_W.transpose() << " vs " << expected.transpose();
  EXPECT_LT((s.angular_momentum_W - s0.angular_momentum_W).norm(), 1e-3);  // no external torque
  EXPECT_NEAR(s.com_vel_W.z(), s0.com_vel_W.z() - robot.gravity * T, 2e-2);
  for (int leg = 0; leg < jump::kNumLegs; ++leg) EXPECT_FALSE(s.foot_contact[leg]);
  // The IMU of a falling body reads (almost) no specific force.
  EXPECT_LT(s.accel_B.norm(), 0.5);
}

TEST_F(SimPlant, BridgeAppliesClampedPdAtThePhysicsRate) {
  // Motion capture on and no command latency: the bridge's own law, read in the step after the write.
  config.body_state_to_controller = true;
  config.command_latency = 0.0;
  auto plant = std::make_shared<jump::sim::MujocoPlant>(robot, config);
  auto bridge = jump::sim::makeMujocoBridge(plant);
  jump::RobotSensors s;
  ASSERT_TRUE(bridge->read(&s));
  EXPECT_TRUE(s.has_body_position);
  EXPECT_NEAR(s.pos_W.z(), robot.standHeight() + config.ground_clearance, 1e-9);
  // A large kp on one joint saturates at the motor limit.
  jump::JointCommands cmd = standCommands(100, 2);
  cmd.q_des[1] += 2.0;
  cmd.kp[1] = 400;
  bridge->write(cmd);
  bridge->advance(0.001);
  EXPECT_NEAR(plant->time(), 0.001, 1e-12);  // two physics steps
  ASSERT_TRUE(bridge->read(&s));
  EXPECT_DOUBLE_EQ(std::abs(s.tau_est[1]), robot.tau_max[1]);
  EXPECT_GT(s.tau_est[1], 0);  // toward q_des
  // Periods that are not a multiple of the step do not drift.
  for (int i = 0; i < 10; ++i) bridge->advance(0.0007);
  EXPECT_NEAR(plant->time(), 0.008, 0.5 * plant->timestep() + 1e-12);
}

TEST_F(SimPlant, BridgeReportsNonFiniteCommandsAsZeroTorqueAndStaysAlive) {
  auto plant = std::make_shared<jump::sim::MujocoPlant>(robot, config);
  auto bridge = jump::sim::makeMujocoBridge(plant);
  jump::JointCommands cmd = standCommands(100, 2);
  cmd.tau_ff[0] = std::nan("");
  bridge->write(cmd);
  bridge->advance(0.01);
  jump::RobotSensors s;
  EXPECT_TRUE(bridge->read(&s));
  EXPECT_EQ(s.tau_est[0], 0.0);
}

TEST_F(SimPlant, TheMotorVoltageLimitCostsTorqueAlongTheMotionOnly) {
  // Cheetah-Software ActuatorModel, 24 V, kt 0.05, R 0.173: a hip (gear 6) at 30 rad/s can push on with
  // 6 * 1.5 * 0.05 * (24 - 2 * 0.05 * 6 * 30) / 0.173 = 15.6 Nm, and brakes with the full 24; a knee (9.33) at
  // 19 rad/s still has its 24 Nm; without the limit every joint has +-24 at any speed.
  jump::JointVector qd{};
  qd[jump::kFR * 3 + jump::kHip] = 30.0;
  qd[jump::kFL * 3 + jump::kKnee] = 19.0;
  qd[jump::kRR * 3 + jump::kKnee] = -25.0;
  for (bool limited : {false, true}) {
    jump::sim::SimConfig c = config;
    c.torque_speed_limit = limited;
    jump::sim::MujocoPlant plant(robot, c);
    plant.setState(Vec3(0, 0, 0.5), jump::Quat::Identity(), robot.standJointVector(), Vec3::Zero(), Vec3::Zero(), qd);
    jump::JointVector lo, hi;
    plant.torqueRange(&lo, &hi);
    const int hip = jump::kFR * 3 + jump::kHip, knee = jump::kFL * 3 + jump::kKnee, fast = jump::kRR * 3 + jump::kKnee;
    EXPECT_NEAR(hi[hip], limited ? 6 * 1.5 * 0.05 * (24 - 2 * 0.05 * 6 * 30) / 0.173 : 24.0, 1e-9);
    EXPECT_DOUBLE_EQ(lo[hip], -24.0);
    EXPECT_DOUBLE_EQ(hi[knee], 24.0);
    EXPECT_NEAR(lo[fast], limited ? -9.33 * 1.5 * 0.05 * (24 - 2 * 0.05 * 9.33 * 25) / 0.173 : -24.0, 1e-9);
    EXPECT_DOUBLE_EQ(hi[fast], 24.0);
    jump::JointCommands push;
    push.tau_ff.fill(100.0);
    EXPECT_NEAR(plant.pdTorque(push)[hip], hi[hip], 1e-12);  // the PD law is clamped to the same range
  }
}

TEST_F(SimPlant, WithSelfCollisionsLegsThatCrossAreANonFootContactAndTheStandIsNot) {
  // Both front legs swung 0.6 rad inward under the trunk, in the air: their feet and shanks meet. Standing, nothing
  // touches but the feet (each thigh starts inside the trunk box: that pair is excluded).
  jump::JointVector crossed = robot.standJointVector();
  for (int leg : {jump::kFR, jump::kFL}) crossed[leg * 3 + jump::kAbad] = -jump::sideSign(leg) * 0.6;
  for (bool self : {false, true}) {
    jump::sim::SimConfig c = config;
    c.self_collision = self;
    jump::sim::MujocoPlant standing(robot, c);
    const jump::JointCommands cmd = standCommands(100, 2);
    for (int i = 0; i < 1000; ++i) ASSERT_TRUE(standing.stepPd(cmd)) << standing.error();
    EXPECT_EQ(standing.state().non_foot_contact_count, 0) << "self_collision " << self;

    jump::sim::MujocoPlant plant(robot, c);
    plant.setState(Vec3(0, 0, 1.0), jump::Quat::Identity(), crossed, Vec3::Zero(), Vec3::Zero(), jump::JointVector{});
    ASSERT_TRUE(plant.step(jump::JointVector{})) << plant.error();
    bool front_legs_touch = false;
    for (const auto& p : plant.contacts()) {
      EXPECT_FALSE(p.is_foot) << p.robot_geom << "/" << p.world_geom;
      const bool fr = p.robot_geom.rfind("FR_", 0) == 0 || p.world_geom.rfind("FR_", 0) == 0;
      const bool fl = p.robot_geom.rfind("FL_", 0) == 0 || p.world_geom.rfind("FL_", 0) == 0;
      front_legs_touch = front_legs_touch || (fr && fl);
    }
    EXPECT_EQ(front_legs_touch, self);
    EXPECT_EQ(plant.state().non_foot_contact_count > 0, self);
  }
}

TEST_F(SimPlant, WithoutMotionCaptureTheBridgeHandsNoBodyState) {
  // The shipped judge tells the controller nothing of B's state, as on the robot without motion capture; with
  // motion capture (the option) it does.
  EXPECT_FALSE(config.body_state_to_controller);
  for (bool body : {true, false}) {
    jump::sim::SimConfig c = config;
    c.body_state_to_controller = body;
    auto plant = std::make_shared<jump::sim::MujocoPlant>(robot, c);
    auto bridge = jump::sim::makeMujocoBridge(plant);
    bridge->write(standCommands(100, 2));
    bridge->advance(0.01);
    jump::RobotSensors s;
    ASSERT_TRUE(bridge->read(&s));
    EXPECT_EQ(s.has_body_position, body);
    EXPECT_EQ(s.pos_W.z() > 0.1, body) << "height " << s.pos_W.z();
  }
}

}  // namespace
