// The MuJoCo plant behind the CAN motor emulator (jump_sim/mujoco_joint_plant.h): what the motors' replies and
// the IMU channel report.
#include <gtest/gtest.h>

#include <cmath>

#include "jump_sim/mujoco_joint_plant.h"
#include "mujoco_warning_guard.h"

namespace {

struct SimJointPlant : ::testing::Test {
  jump::RobotModel robot = jump::loadRobotModel(jump::defaultRobotConfigPath());
  jump::sim::SimConfig config = jump::sim::loadSimConfig(jump::sim::defaultSimConfigPath());

  // Joint PD to the stand on the plant's own joint state, 1 ms per step.
  static void holdStand(jump::sim::MujocoJointPlant* plant, const jump::JointVector& stand, int steps) {
    for (int k = 0; k < steps; ++k) {
      jump::JointVector tau{};
      const jump::JointVector q = plant->q(), qd = plant->qd();
      for (int i = 0; i < jump::kNumJoints; ++i) tau[i] = 100 * (stand[i] - q[i]) - 2 * qd[i];
      plant->step(tau, 0.001);
    }
  }
};

TEST_F(SimJointPlant, StandsUnderJointPdAndReportsTheTrueStateWithoutNoise) {
  config.joint_position_noise = config.joint_velocity_noise = config.gyro_noise = 0;
  jump::sim::MujocoJointPlant plant(robot, config, nullptr);
  holdStand(&plant, robot.standJointVector(), 1000);
  EXPECT_NEAR(plant.time(), 1.0, 1e-9);  // two 0.5 ms physics steps per 1 ms step
  EXPECT_NEAR(plant.imu().pos_W.z(), robot.standHeight(), 0.02);
  EXPECT_NEAR(plant.maxHeight(), plant.plant().state().base_pos_W.z(), 0.05);
  for (int i = 0; i < jump::kNumJoints; ++i) {
    EXPECT_EQ(plant.measuredQ()[i], plant.q()[i]);
    EXPECT_EQ(plant.measuredQd()[i], plant.qd()[i]);
  }
  EXPECT_EQ(plant.imu().gyro_B, plant.plant().state().omega_B);
}

TEST_F(SimJointPlant, EncodersAndGyroCarryTheConfiguredNoiseAndTheBodyStateFollowsTheConfig) {
  config.joint_position_noise = 0.01;
  config.gyro_noise = 0.01;
  config.body_state_to_controller = false;
  jump::sim::MujocoJointPlant plant(robot, config, nullptr);
  holdStand(&plant, robot.standJointVector(), 10);
  int differ = 0;
  for (int i = 0; i < jump::kNumJoints; ++i) differ += plant.measuredQ()[i] != plant.q()[i];
  EXPECT_EQ(differ, jump::kNumJoints);
  EXPECT_NE(plant.imu().gyro_B, plant.plant().state().omega_B);
  EXPECT_FALSE(plant.imu().has_body_position);
}

}  // namespace
