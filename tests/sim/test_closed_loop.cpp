// Closed-loop runs of planner-independent jumps: the runner, metrics and success criteria.
#include <gtest/gtest.h>

#include <cstdio>

#include "jump_sim/hop_trajectory.h"
#include "jump_sim/jump_run.h"
#include "jump_sim/playback_controller.h"

namespace {

struct SimClosedLoop : ::testing::Test {
  jump::RobotModel robot = jump::loadRobotModel(jump::defaultRobotConfigPath());
  jump::sim::SimConfig config = jump::sim::loadSimConfig(jump::sim::defaultSimConfigPath());
};

TEST_F(SimClosedLoop, PlaybackHopLandsOnTargetAndStands) {
  jump::sim::HopSpec spec;
  spec.distance = 0.15;
  const jump::Trajectory traj = jump::sim::makeHopTrajectory(robot, spec);
  const jump::JumpTask task = jump::sim::hopTask(spec);
  jump::sim::MujocoPlant plant(robot, config, &task);
  auto ctrl = jump::sim::makePlaybackController(robot, jump::sim::PlaybackConfig{}, &traj);
  jump::sim::RunOptions opt;
  opt.plan = &traj;
  const jump::sim::JumpMetrics m = jump::sim::runClosedLoop(plant, *ctrl, task, opt);
  EXPECT_TRUE(m.success) << jump::sim::metricsJson(m);
  RecordProperty("metrics", jump::sim::metricsJson(m));
  std::printf("%s\n", jump::sim::metricsJson(m).c_str());
  EXPECT_TRUE(m.jumped);
  EXPECT_NEAR(m.takeoff_time, traj.info.takeoff_time, 0.03);
  EXPECT_NEAR(m.touchdown_time, traj.info.touchdown_time, 0.05);
  EXPECT_GT(m.peak_torque_nm, 5.0);
  EXPECT_LE(m.peak_torque_nm, 24.0 + 1e-9);
  EXPECT_GT(m.realtime_factor, 1.0);
}

TEST_F(SimClosedLoop, TargetFarAwayIsReportedAsPositionFailure) {
  jump::sim::HopSpec spec;
  spec.distance = 0.15;
  const jump::Trajectory traj = jump::sim::makeHopTrajectory(robot, spec);
  jump::JumpTask task = jump::sim::hopTask(spec);
  task.distance = 0.6;  // the hop cannot get there
  jump::sim::MujocoPlant plant(robot, config, &task);
  auto ctrl = jump::sim::makePlaybackController(robot, jump::sim::PlaybackConfig{}, &traj);
  const jump::sim::JumpMetrics m = jump::sim::runClosedLoop(plant, *ctrl, task, jump::sim::RunOptions{});
  EXPECT_FALSE(m.success);
  EXPECT_GT(m.landing_position_error_m, 0.3);
  EXPECT_NE(m.failure.find("from the target"), std::string::npos) << m.failure;
}

TEST_F(SimClosedLoop, AnObstacleInTheWayIsANonFootContact) {
  jump::sim::HopSpec spec;
  spec.distance = 0.15;
  const jump::Trajectory traj = jump::sim::makeHopTrajectory(robot, spec);
  jump::JumpTask task = jump::sim::hopTask(spec);
  // A box the trunk flies into: its lower edge sits below the trunk's flight path.
  task.addObstacle({jump::Obstacle::Kind::kAerial, -0.3, 0.5, robot.standHeight() + 0.08});
  jump::sim::MujocoPlant plant(robot, config, &task);
  auto ctrl = jump::sim::makePlaybackController(robot, jump::sim::PlaybackConfig{}, &traj);
  const jump::sim::JumpMetrics m = jump::sim::runClosedLoop(plant, *ctrl, task, jump::sim::RunOptions{});
  EXPECT_FALSE(m.success);
  EXPECT_GT(m.non_foot_contacts, 0) << jump::sim::metricsJson(m);
}

TEST_F(SimClosedLoop, AFlipThatDoesNotRotateIsAnOrientationFailure) {
  // The hop lands upright, which for a back flip (target -2 pi = upright) must not count.
  jump::sim::HopSpec spec;
  spec.distance = 0.01;
  const jump::Trajectory traj = jump::sim::makeHopTrajectory(robot, spec);
  jump::JumpTask task = jump::defaultTask(jump::JumpFamily::kBackFlip);
  jump::sim::MujocoPlant plant(robot, config, &task);
  jump::sim::PlaybackConfig pc;
  pc.tuck_for_flips = false;
  auto ctrl = jump::sim::makePlaybackController(robot, pc, &traj);
  const jump::sim::JumpMetrics m = jump::sim::runClosedLoop(plant, *ctrl, task, jump::sim::RunOptions{});
  EXPECT_FALSE(m.success);
  EXPECT_GT(m.landing_orientation_error_rad, 6.0) << jump::sim::metricsJson(m);
}

}  // namespace
