// The MJCF Mini Cheetah agrees with jump::RobotModel / LegKinematics / compositeInertia.
#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

#include <random>
#include <string>
#include <vector>

#include "jump/composite_inertia.h"
#include "jump/leg_kinematics.h"
#include "jump_sim/mjcf_builder.h"
#include "jump_sim/mujoco_plant.h"
#include "jump_sim/sim_config.h"
#include "../support/config_edit.h"

namespace {

using jump::Mat3;
using jump::Vec3;

struct SimModel : ::testing::Test {
  jump::RobotModel robot = jump::loadRobotModel(jump::defaultRobotConfigPath());
  jump::sim::SimConfig config = jump::sim::loadSimConfig(jump::sim::defaultSimConfigPath());
};

// Whole-robot inertia about its CoM in the trunk frame, computed from MuJoCo's bodies.
Mat3 mujocoWholeInertia(const mjModel* m, const mjData* d, Vec3* com_out) {
  Vec3 com = Vec3::Zero();
  double mass = 0;
  for (int b = 1; b < m->nbody; ++b) {
    com += m->body_mass[b] * Vec3(d->xipos[3 * b], d->xipos[3 * b + 1], d->xipos[3 * b + 2]);
    mass += m->body_mass[b];
  }
  com /= mass;
  Mat3 I = Mat3::Zero();
  for (int b = 1; b < m->nbody; ++b) {
    Mat3 R;
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c) R(r, c) = d->ximat[9 * b + 3 * r + c];
    const Vec3 diag(m->body_inertia[3 * b], m->body_inertia[3 * b + 1], m->body_inertia[3 * b + 2]);
    const Vec3 p = Vec3(d->xipos[3 * b], d->xipos[3 * b + 1], d->xipos[3 * b + 2]) - com;
    I += R * diag.asDiagonal() * R.transpose() + m->body_mass[b] * (p.squaredNorm() * Mat3::Identity() - p * p.transpose());
  }
  *com_out = com;
  return I;
}

TEST_F(SimModel, TotalMassIsTheModelsMass) {
  jump::sim::MujocoPlant plant(robot, config);
  double mass = 0;
  for (int b = 1; b < plant.mjModel()->nbody; ++b) mass += plant.mjModel()->body_mass[b];
  EXPECT_NEAR(mass, robot.mass, 1e-9);
  EXPECT_NEAR(mass, 10.4, 1e-9);
}

TEST_F(SimModel, FeetMatchLegKinematicsForRandomJointAnglesOnAllLegs) {
  jump::sim::MujocoPlant plant(robot, config);
  const jump::LegKinematics kin(robot);
  std::mt19937 rng(7);
  for (int trial = 0; trial < 50; ++trial) {
    jump::JointVector q{};
    for (int i = 0; i < jump::kNumJoints; ++i) {
      const int j = i % 3;
      std::uniform_real_distribution<double> u(robot.q_min[j], robot.q_max[j]);
      q[i] = u(rng);
    }
    plant.setState(Vec3(0.3, -0.2, 1.0), jump::Quat::Identity(), q, Vec3::Zero(), Vec3::Zero(), {});
    const jump::sim::PlantState s = plant.state();
    for (int leg = 0; leg < jump::kNumLegs; ++leg) {
      const Vec3 ql(q[leg * 3], q[leg * 3 + 1], q[leg * 3 + 2]);
      const Vec3 expected = kin.footInBody(leg, ql);
      const Vec3 got = s.foot_pos_W[leg] - s.base_pos_W;
      EXPECT_LT((got - expected).norm(), 1e-9) << "leg " << jump::legName(leg) << " trial " << trial;
    }
  }
}

TEST_F(SimModel, PositiveHipSwingsFootForwardAndStandPutsKneeBehindHip) {
  jump::sim::MujocoPlant plant(robot, config);
  jump::JointVector q = robot.standJointVector();
  plant.setState(Vec3(0, 0, 1), jump::Quat::Identity(), q, Vec3::Zero(), Vec3::Zero(), {});
  const mjModel* m = plant.mjModel();
  const mjData* d = plant.mjData();
  for (int leg = 0; leg < jump::kNumLegs; ++leg) {
    const int thigh = mj_name2id(m, mjOBJ_BODY, (std::string(jump::legName(leg)) + "_thigh").c_str());
    const int shank = mj_name2id(m, mjOBJ_BODY, (std::string(jump::legName(leg)) + "_shank").c_str());
    // The knee (shank body origin) sits behind the hip pitch joint (thigh body origin) at the stand.
    EXPECT_LT(d->xpos[3 * shank], d->xpos[3 * thigh] - 0.1) << jump::legName(leg);
  }
  const double foot_x0 = plant.state().foot_pos_W[0].x();
  q[1] += 0.2;  // FR hip
  plant.setState(Vec3(0, 0, 1), jump::Quat::Identity(), q, Vec3::Zero(), Vec3::Zero(), {});
  EXPECT_GT(plant.state().foot_pos_W[0].x(), foot_x0 + 0.02);
}

TEST_F(SimModel, WholeRobotInertiaMatchesCompositeInertiaInEveryPosture) {
  jump::sim::MujocoPlant plant(robot, config);
  std::mt19937 rng(3);
  for (int trial = 0; trial < 6; ++trial) {
    jump::JointVector q = robot.standJointVector();
    if (trial > 0)
      for (int i = 0; i < jump::kNumJoints; ++i) {
        std::uniform_real_distribution<double> u(robot.q_min[i % 3], robot.q_max[i % 3]);
        q[i] = u(rng);
      }
    plant.setState(Vec3(0, 0, 1), jump::Quat::Identity(), q, Vec3::Zero(), Vec3::Zero(), {});
    Vec3 com;
    const Mat3 I = mujocoWholeInertia(plant.mjModel(), plant.mjData(), &com);
    const Mat3 expected = jump::compositeInertia(robot, q);
    EXPECT_LT((I - expected).cwiseAbs().maxCoeff(), 1e-6) << "trial " << trial << "\n" << I << "\n" << expected;
    EXPECT_LT((com - Vec3(0, 0, 1) - jump::compositeComOffset(robot, q)).norm(), 1e-9);
    if (trial == 0) {
      EXPECT_LT((I.diagonal() - robot.body_inertia_B).norm(), 1e-6);
    }
  }
}

TEST_F(SimModel, LegMotionMomentumMatchesCompositeInternalMomentum) {
  // The flight rotation's input: swinging legs with the trunk at rest carry h about the whole CoM.
  jump::sim::MujocoPlant plant(robot, config);
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> rate(-15, 15);
  for (int trial = 0; trial < 4; ++trial) {
    jump::JointVector q = robot.standJointVector(), qd{};
    for (int i = 0; i < jump::kNumJoints; ++i) {
      std::uniform_real_distribution<double> u(robot.q_min[i % 3], robot.q_max[i % 3]);
      q[i] = u(rng);
      qd[i] = rate(rng);
    }
    plant.setState(Vec3(0, 0, 1), jump::Quat::Identity(), q, Vec3::Zero(), Vec3::Zero(), qd);
    // MuJoCo's whole-robot momentum about the CoM, the base at rest (MJCF numbers carry 10 digits).
    const Vec3 L = plant.state().angular_momentum_W;
    const Vec3 h = jump::compositeInternalMomentum(robot, q, qd);
    EXPECT_LT((L - h).norm(), 1e-7) << "trial " << trial << ": " << L.transpose() << " vs "
                                   << h.transpose();
  }
}

TEST_F(SimModel, JointsCarryLimitsArmatureDampingAndTorqueLimits) {
  jump::sim::MujocoPlant plant(robot, config);
  const mjModel* m = plant.mjModel();
  for (int leg = 0; leg < jump::kNumLegs; ++leg)
    for (int j = 0; j < 3; ++j) {
      const std::string name = jump::sim::jointName(leg, j);
      const int jid = mj_name2id(m, mjOBJ_JOINT, name.c_str());
      ASSERT_GE(jid, 0) << name;
      EXPECT_TRUE(m->jnt_limited[jid]);
      EXPECT_DOUBLE_EQ(m->jnt_range[2 * jid], robot.q_min[j]);
      EXPECT_DOUBLE_EQ(m->jnt_range[2 * jid + 1], robot.q_max[j]);
      const int dof = m->jnt_dofadr[jid];
      EXPECT_NEAR(m->dof_armature[dof], robot.rotor_inertia * robot.gear_ratio[j] * robot.gear_ratio[j], 1e-12);
      EXPECT_DOUBLE_EQ(m->dof_damping[dof], robot.joint_damping);
      const int aid = mj_name2id(m, mjOBJ_ACTUATOR, name.c_str());
      EXPECT_TRUE(m->actuator_ctrllimited[aid]);
      EXPECT_DOUBLE_EQ(m->actuator_ctrlrange[2 * aid + 1], 24.0);
      // Axes: ab/ad about +x, hip and knee about -y (Cheetah-Software).
      const Vec3 axis(m->jnt_axis[3 * jid], m->jnt_axis[3 * jid + 1], m->jnt_axis[3 * jid + 2]);
      EXPECT_LT((axis - (j == 0 ? Vec3(1, 0, 0) : Vec3(0, -1, 0))).norm(), 1e-12) << name;
    }
  // Friction and cone from the sim config.
  EXPECT_EQ(m->opt.cone, mjCONE_ELLIPTIC);
  EXPECT_DOUBLE_EQ(m->opt.impratio, 10.0);
  EXPECT_DOUBLE_EQ(m->opt.timestep, 0.0005);
}

TEST_F(SimModel, TaskSceneHasObstaclesAlongTheFamilysAxisAndTheDesk) {
  jump::JumpTask side = jump::defaultTask(jump::JumpFamily::kLeftFlip);
  side.addObstacle({jump::Obstacle::Kind::kGround, 0.1, 0.2, 0.27});
  jump::sim::MujocoPlant plant(robot, config, &side);
  const mjModel* m = plant.mjModel();
  const int g = mj_name2id(m, mjOBJ_GEOM, "obstacle0");
  ASSERT_GE(g, 0);
  EXPECT_NEAR(m->geom_pos[3 * g + 1], 0.15, 1e-12);  // along y for a frontal family
  EXPECT_NEAR(m->geom_size[3 * g + 1], 0.05, 1e-12);
  EXPECT_NEAR(m->geom_pos[3 * g + 2] + m->geom_size[3 * g + 2], 0.27, 1e-12);

  jump::JumpTask desk = jump::defaultTask(jump::JumpFamily::kFrontJump);
  desk.landing_height = 0.27;
  desk.landing_surface_start = 0.35;
  jump::sim::MujocoPlant plant2(robot, config, &desk);
  const int d = mj_name2id(plant2.mjModel(), mjOBJ_GEOM, "desk");
  ASSERT_GE(d, 0);
  EXPECT_NEAR(plant2.mjModel()->geom_pos[3 * d] - plant2.mjModel()->geom_size[3 * d], 0.35, 1e-12);
  EXPECT_NEAR(2 * plant2.mjModel()->geom_size[3 * d + 2], 0.27, 1e-12);
}

TEST_F(SimModel, BadSimConfigNamesEveryProblem) {
  const std::string path = ::testing::TempDir() + "/bad_sim.yaml";
  FILE* f = std::fopen(path.c_str(), "w");
  ASSERT_TRUE(f);
  std::fputs("timestep: -1\nintegrator: magic\ncontact: {cone: round}\nsensor_noise: {joint_velocity: -0.5}\n", f);
  std::fclose(f);
  try {
    jump::sim::loadSimConfig(path);
    FAIL() << "expected ConfigError";
  } catch (const jump::ConfigError& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("timestep"), std::string::npos) << msg;
    EXPECT_NE(msg.find("integrator"), std::string::npos) << msg;
    EXPECT_NE(msg.find("cone"), std::string::npos) << msg;
    EXPECT_NE(msg.find("impratio"), std::string::npos) << msg;
    EXPECT_NE(msg.find("robot"), std::string::npos) << msg;
    EXPECT_NE(msg.find("joint_velocity"), std::string::npos) << msg;  // a noise std must be >= 0
    EXPECT_NE(msg.find("gyro"), std::string::npos) << msg;            // a given section is complete
  }
}

TEST(SimConfig, AMisspeltKeyIsRefusedByItsPath) {
  jump::test::expectRefusals(jump::sim::defaultSimConfigPath(), jump::sim::loadSimConfig, {
      {"  impratio: 10", "  imp_ratio: 10", "unknown key contact.imp_ratio"},
      {"  trunk_mass_fraction: 0.10", "  trunk_mass_fractoin: 0.10", "unknown key randomization.trunk_mass_fractoin"},
      {"  obstacle_width: 2.0", "  obstacle_width: 2.0\n  obstacle_widht: 2.0", "unknown key scene.obstacle_widht"}});
}

TEST(SimConfig, ANonNumberIsRefusedNeverZero) {
  jump::test::expectRefusals(jump::sim::defaultSimConfigPath(), jump::sim::loadSimConfig, {
      {"  friction: 0.7", "  friction: high", "contact.friction is not a number"},
      {"  condim: 3", "  condim: 3.5", "contact.condim is not an integer"},
      {"  condim: 3", "  condim: 2", "contact.condim must be 1, 3, 4 or 6"},
      {"  friction: [0.45, 0.9]", "  friction: [0.45, x]", "randomization.friction[1] is not a number"}});
}

TEST_F(SimModel, ShippedJudgeSeesWhatTheRobotSees) {
  // The certificate's judge is no easier than the robot (docs/simulation.md "The judge"): legs collide with each
  // other, no motion capture, a control tick of command latency, sensor noise at the Mini Cheetah's levels
  // (rotor encoder through the gearbox, filtered differenced speed, 3DM-GX5-25), the motors' voltage limit,
  // and the real legs' mass.
  EXPECT_TRUE(config.self_collision);
  EXPECT_FALSE(config.body_state_to_controller);
  EXPECT_GE(config.command_latency, 0.001);
  EXPECT_EQ(config.joint_position_noise, 0.0003);
  EXPECT_EQ(config.joint_velocity_noise, 0.1);
  EXPECT_EQ(config.gyro_noise, 0.003);
  EXPECT_TRUE(config.torque_speed_limit);
  EXPECT_GE(robot.legMass(), 1.2);
}

}  // namespace
