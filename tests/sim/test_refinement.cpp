// Closed-loop refinement: zero parameters reproduce the plan; tuning improves a plan that misses.
#include <gtest/gtest.h>

#include "jump/joint_energy.h"
#include "jump/trajectory.h"
#include "jump_sim/hop_trajectory.h"
#include "jump_sim/playback_controller.h"
#include "jump_sim/refinement.h"

namespace {

struct SimRefinement : ::testing::Test {
  jump::RobotModel robot = jump::loadRobotModel(jump::defaultRobotConfigPath());
  jump::sim::SimConfig config = jump::sim::loadSimConfig(jump::sim::defaultSimConfigPath());
  jump::sim::ControllerFactory playback() const {
    return [this](const jump::JumpTask&, const jump::Trajectory& traj) {
      return jump::sim::makePlaybackController(robot, jump::sim::PlaybackConfig{}, &traj);
    };
  }
};

TEST_F(SimRefinement, ZeroParametersReproduceThePlan) {
  const jump::Trajectory plan = jump::sim::makeHopTrajectory(robot, jump::sim::HopSpec{});
  const jump::Trajectory same = jump::sim::applyRefinement(plan, jump::sim::RefineParams{});
  ASSERT_EQ(same.frames.size(), plan.frames.size());
  for (size_t k = 0; k < plan.frames.size(); ++k) {
    EXPECT_NEAR(same.frames[k].t, plan.frames[k].t, 1e-12);
    for (int i = 0; i < jump::kNumJoints; ++i) {
      EXPECT_NEAR(same.frames[k].q[i], plan.frames[k].q[i], 1e-9);
      EXPECT_NEAR(same.frames[k].tau_ff[i], plan.frames[k].tau_ff[i], 1e-9);
    }
  }
}

TEST_F(SimRefinement, RefinedPlannerTrajectoriesStayLoadable) {
  // A planner trajectory ends with an extra frame at T3 off the grid; refinement resamples onto the grid alone,
  // so the refined touchdown falls after the last frame (by less than a period). The file reader must take it:
  // libraries store refined trajectories.
  for (const char* name : {"window_30cm.traj", "back_flip.traj", "yaw_spin_90deg.traj", "left_flip_over_27cm.traj"}) {
    const jump::Trajectory plan = jump::readTrajectory(std::string(JUMP_SIM_TEST_DATA) + "/" + name);
    for (double shift : {-0.013, 0.0, 0.007}) {
      jump::sim::RefineParams p;
      p.takeoff_shift = shift;
      p.push_scale = 0.05;
      const jump::Trajectory r = jump::sim::applyRefinement(plan, p);
      EXPECT_NO_THROW(jump::decodeTrajectory(jump::encodeTrajectory(r), name)) << name << " shift " << shift;
    }
  }
}

TEST_F(SimRefinement, ARefinedEntryCarriesItsRefinedTrajectorysEnergy) {
  // A stronger push and a later take-off change the torques and the timing: the index must not keep the plan's
  // energy for the refined file.
  const jump::Trajectory plan = jump::readTrajectory(std::string(JUMP_SIM_TEST_DATA) + "/back_flip.traj");
  jump::sim::RefineParams p;
  p.push_scale = 0.2;
  p.takeoff_shift = 0.01;
  const jump::Trajectory refined = jump::sim::applyRefinement(plan, p);
  jump::LibraryEntry e;
  e.id = "back_flip";
  e.file = "back_flip.traj";
  e.optimal_energy_cost = jump::trajectoryEnergy(plan);
  jump::sim::adoptRefinedTrajectory("back_flip_refined.traj", refined, &e);
  EXPECT_EQ(e.file, "back_flip_refined.traj");
  EXPECT_DOUBLE_EQ(e.optimal_energy_cost, jump::trajectoryEnergy(refined));
  EXPECT_GT(e.optimal_energy_cost, 1.1 * jump::trajectoryEnergy(plan));  // 20 % more push torque
}

TEST_F(SimRefinement, ParametersDoWhatTheySay) {
  const jump::Trajectory plan = jump::sim::makeHopTrajectory(robot, jump::sim::HopSpec{});
  jump::sim::RefineParams p;
  p.push_scale = 0.2;
  p.takeoff_shift = 0.02;
  p.landing_hip = 0.3;
  const jump::Trajectory r = jump::sim::applyRefinement(plan, p);
  EXPECT_NEAR(r.info.takeoff_time, plan.info.takeoff_time + 0.02, 1e-12);
  EXPECT_NEAR(r.info.touchdown_time, plan.info.touchdown_time + 0.02, 1e-12);
  const jump::TrajectoryFrame a = plan.sample(0.05), b = r.sample(0.05 * (plan.info.takeoff_time + 0.02) / plan.info.takeoff_time);
  // Same point of the push (resampled: linear interpolation error), 20 % more torque.
  EXPECT_NEAR(b.tau_ff[2], 1.2 * a.tau_ff[2], 0.01);
  EXPECT_NEAR(b.q[2], a.q[2], 1e-3);
  const jump::TrajectoryFrame late_plan = plan.sample(plan.info.touchdown_time - 0.01);
  const jump::TrajectoryFrame late = r.sample(r.info.touchdown_time - 0.01);
  EXPECT_NEAR(late.q[1] - late_plan.q[1], 0.3, 1e-6);  // hip moved for the landing
}

TEST_F(SimRefinement, PushLeanMovesEveryHipThroughThePushOnly) {
  const jump::Trajectory plan = jump::sim::makeHopTrajectory(robot, jump::sim::HopSpec{});
  jump::sim::RefineParams p;
  p.push_lean = -0.03;
  const jump::Trajectory r = jump::sim::applyRefinement(plan, p);
  ASSERT_EQ(r.frames.size(), plan.frames.size());
  int stance = 0, flight = 0;
  for (size_t k = 0; k < plan.frames.size(); ++k) {
    const jump::JumpPhase phase = plan.frames[k].phase;
    const bool push = phase == jump::JumpPhase::kFourFeet || phase == jump::JumpPhase::kTwoFeet;
    (push ? stance : flight)++;
    for (int leg = 0; leg < jump::kNumLegs; ++leg) {
      const int hip = leg * 3 + jump::kHip;
      EXPECT_NEAR(r.frames[k].q[hip] - plan.frames[k].q[hip], push ? -0.03 : 0.0, 1e-12);
      EXPECT_NEAR(r.frames[k].q[leg * 3 + jump::kKnee], plan.frames[k].q[leg * 3 + jump::kKnee], 1e-9);
      EXPECT_NEAR(r.frames[k].tau_ff[leg * 3 + jump::kHip], plan.frames[k].tau_ff[leg * 3 + jump::kHip], 1e-9);
    }
  }
  EXPECT_GT(stance, 10);
  EXPECT_GT(flight, 10);
}

TEST_F(SimRefinement, RefinementImprovesAPlanThatFallsShort) {
  jump::sim::HopSpec spec;
  spec.distance = 0.15;
  const jump::Trajectory plan = jump::sim::makeHopTrajectory(robot, spec);
  jump::JumpTask task = jump::sim::hopTask(spec);
  task.distance = 0.30;  // the plan lands ~0.15 m short
  jump::sim::RefineOptions opt;
  opt.max_rollouts = 12;
  const jump::sim::RefineResult r =
      jump::sim::refineTrajectory(robot, config, task, plan, playback(), opt);
  EXPECT_FALSE(r.before.success);
  EXPECT_LT(r.fitness_after, r.fitness_before);
  EXPECT_LT(r.after.landing_position_error_m, r.before.landing_position_error_m);
  EXPECT_LE(r.rollouts, 12);
}

}  // namespace
