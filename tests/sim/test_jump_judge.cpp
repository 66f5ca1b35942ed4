// The run's event detector and the judge's decision (jump_events.h, jump_judge.h) on a robot standing in
// MuJoCo, without a controller: what each names as a reason to fail.
#include <gtest/gtest.h>

#include <cmath>

#include "jump_sim/jump_events.h"
#include "jump_sim/jump_judge.h"
#include "mujoco_warning_guard.h"

namespace {

using jump::sim::JumpMetrics;
using jump::sim::MujocoPlant;
using jump::sim::PlantState;
using jump::sim::RunEnd;

struct SimJumpJudge : ::testing::Test {
  jump::RobotModel robot = jump::loadRobotModel(jump::defaultRobotConfigPath());
  jump::sim::SimConfig config = jump::sim::loadSimConfig(jump::sim::defaultSimConfigPath());
  // A jump of no distance: its target is the stand the robot holds.
  jump::JumpTask task = [] {
    jump::JumpTask t = jump::defaultTask(jump::JumpFamily::kFrontJump);
    t.distance = 0;
    return t;
  }();

  // Holds the stand under joint PD for `seconds`, one detector observation per 1 ms tick.
  PlantState stand(MujocoPlant* plant, double seconds, double plan_start, JumpMetrics* m) const {
    jump::JointCommands cmd;
    cmd.q_des = robot.standJointVector();
    cmd.kp.fill(100);
    cmd.kd.fill(2);
    jump::sim::JumpEventDetector events(task.family, 0.001);
    PlantState st;
    for (int k = 0; k < static_cast<int>(std::lround(seconds / 0.001)); ++k) {
      for (int i = 0; i < 2; ++i) EXPECT_TRUE(plant->stepPd(cmd)) << plant->error();
      plant->state(&st);
      events.observe(*plant, st, plan_start, m);
    }
    return st;
  }
};

TEST_F(SimJumpJudge, StandingFeetDownIsNoTakeoffAndAStillStandAfterALandingPassesTheStandCheck) {
  MujocoPlant plant(robot, config);
  JumpMetrics m;
  const PlantState st = stand(&plant, 1.5, 0.0, &m);
  EXPECT_FALSE(m.jumped);
  EXPECT_LT(m.takeoff_time, 0);
  EXPECT_EQ(m.non_foot_contacts, 0);
  EXPECT_EQ(jump::sim::feetDown(st), jump::kNumLegs);
  RunEnd end;
  end.landed = true;
  jump::sim::judgeRun(plant, task, jump::sim::RunOptions{}, st, jump::sim::rotationAxis(task.family), 0.0, end, &m);
  EXPECT_TRUE(m.stood_after) << m.failure;
  // Only the missing take-off fails it.
  EXPECT_FALSE(m.success);
  EXPECT_EQ(m.failure, "never left the ground");
}

TEST_F(SimJumpJudge, NamesEveryReasonAStandFails) {
  MujocoPlant plant(robot, config);
  JumpMetrics m;
  const PlantState st = stand(&plant, 1.0, -1.0, &m);
  m.jumped = true;
  RunEnd end;  // the controller never reported landed
  end.stop_reason = "controller fault: test";
  jump::sim::judgeRun(plant, task, jump::sim::RunOptions{}, st, jump::sim::rotationAxis(task.family), 0.0, end, &m);
  EXPECT_FALSE(m.stood_after);
  EXPECT_FALSE(m.success);
  EXPECT_EQ(m.failure.rfind("controller fault: test; not standing after (feet down 4", 0), 0u) << m.failure;
}

TEST_F(SimJumpJudge, ARotationShortOfAFlipIsJudgedByTheContinuousAngle) {
  MujocoPlant plant(robot, config);
  JumpMetrics m;
  jump::JumpTask flip = jump::defaultTask(jump::JumpFamily::kBackFlip);
  flip.distance = 0;
  const PlantState st = stand(&plant, 1.0, -1.0, &m);
  m.jumped = true;
  RunEnd end;
  end.landed = true;
  // Upright at the end but turned by nothing: a full turn off the target.
  jump::sim::judgeRun(plant, flip, jump::sim::RunOptions{}, st, jump::sim::rotationAxis(flip.family), 0.0, end, &m);
  EXPECT_NEAR(m.landing_orientation_error_rad, 2 * M_PI, 1e-9);
  EXPECT_NE(m.failure.find("orientation off by"), std::string::npos) << m.failure;
}

}  // namespace
