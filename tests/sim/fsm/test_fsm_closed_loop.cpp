// The project's controller (jump::fsm::JumpController) in the loop with the MuJoCo plant.
#include <gtest/gtest.h>

#include "jump_sim/fsm_loop_controller.h"
#include "jump_sim/hop_trajectory.h"
#include "jump_sim/jump_run.h"
#include "jump_sim/mujoco_bridge.h"

namespace {

struct SimFsmClosedLoop : ::testing::Test {
  jump::RobotModel robot = jump::loadRobotModel(jump::defaultRobotConfigPath());
  jump::sim::SimConfig config = jump::sim::loadSimConfig(jump::sim::defaultSimConfigPath());
};

TEST_F(SimFsmClosedLoop, ControllerStandsTheRobotUpAndHoldsIt) {
  jump::sim::HopSpec spec;
  const jump::Trajectory traj = jump::sim::makeHopTrajectory(robot, spec);
  auto ctrl = jump::sim::makeFsmControllerForTrajectory(robot, "", jump::sim::hopTask(spec), traj);
  auto plant = std::make_shared<jump::sim::MujocoPlant>(robot, config);
  auto bridge = jump::sim::makeMujocoBridge(plant);
  jump::RobotSensors s;
  jump::JointCommands c;
  std::string why;
  ctrl->standUp(&why);
  for (int i = 0; i < 2500; ++i) {
    ASSERT_TRUE(bridge->read(&s));
    ctrl->tick(s, true, &c);
    bridge->write(c);
    bridge->advance(ctrl->dt());
  }
  const jump::sim::PlantState st = plant->state();
  EXPECT_TRUE(ctrl->readyToJump()) << ctrl->fault();
  EXPECT_NEAR(st.base_pos_W.z(), robot.standHeight(), 0.03);
  EXPECT_EQ(st.non_foot_contact_count, 0);
}

TEST_F(SimFsmClosedLoop, HopWithTheControllerLandsAndStands) {
  jump::sim::HopSpec spec;
  spec.distance = 0.15;
  const jump::Trajectory traj = jump::sim::makeHopTrajectory(robot, spec);
  const jump::JumpTask task = jump::sim::hopTask(spec);
  auto ctrl = jump::sim::makeFsmControllerForTrajectory(robot, "", task, traj);
  jump::sim::MujocoPlant plant(robot, config, &task);
  jump::sim::RunOptions opt;
  opt.plan = &traj;
  const jump::sim::JumpMetrics m = jump::sim::runClosedLoop(plant, *ctrl, task, opt);
  EXPECT_TRUE(m.success) << jump::sim::metricsJson(m);
  EXPECT_EQ(m.controller, "fsm");
  EXPECT_NEAR(m.takeoff_time, traj.info.takeoff_time, 0.03);
}

TEST_F(SimFsmClosedLoop, ABrokenBackEndSendsTheControllerToDamping) {
  // A plant that has failed (read() false) must end the run as a controller fault, not a hang.
  jump::sim::HopSpec spec;
  const jump::Trajectory traj = jump::sim::makeHopTrajectory(robot, spec);
  auto ctrl = jump::sim::makeFsmControllerForTrajectory(robot, "", jump::sim::hopTask(spec), traj);
  jump::RobotSensors s;
  jump::JointCommands c;
  for (int i = 0; i < 10; ++i) ctrl->tick(s, false, &c);
  EXPECT_EQ(ctrl->stage(), jump::sim::LoopStage::kFault);
  for (int i = 0; i < jump::kNumJoints; ++i) EXPECT_EQ(c.kp[i], 0.0);
}

}  // namespace
