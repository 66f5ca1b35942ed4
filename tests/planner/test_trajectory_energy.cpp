// A plan's energy (PlanResult::energy_j, the planner's rollout integral) and the energy of its trajectory's
// frames (jump::trajectoryEnergy, what the index stores for a refined entry) are the same integral of
// sum |tau qd| on two time grids: they agree to the grids' difference (0.1 % for these two; a refined
// trajectory with a 20 % stronger push is 20 % off).
#include <gtest/gtest.h>

#include "jump/joint_energy.h"
#include "jump_planner/plan.h"
#include "planner_test_support.h"

namespace jump::planner {
namespace {

TEST(TrajectoryEnergy, TheTrajectoryOfAPlanIntegratesToThePlansEnergy) {
  for (JumpFamily family : {JumpFamily::kFrontJump, JumpFamily::kBackFlip}) {
    PlanOptions o;
    o.budget = 3000;
    o.seed = 5;
    o.threads = 1;
    o.keep_infeasible_trajectory = true;
    const PlanResult plan = planJump(test::robot(), test::config(), defaultTask(family), o);
    ASSERT_FALSE(plan.trajectory.frames.empty()) << familyName(family);
    ASSERT_GT(plan.energy_j, 1.0) << familyName(family);
    EXPECT_NEAR(trajectoryEnergy(plan.trajectory), plan.energy_j, 0.005 * plan.energy_j) << familyName(family);
  }
}

TEST(TrajectoryEnergy, IsTheTrapezoidOfTheAbsoluteJointPower) {
  Trajectory t;
  for (int k = 0; k < 3; ++k) {
    TrajectoryFrame f;
    f.t = 0.01 * k;
    f.tau_ff[0] = 2.0;
    f.qd[0] = k == 1 ? -3.0 : 1.0;  // |tau qd|: 2, 6, 2 W
    f.tau_ff[7] = -1.0;
    f.qd[7] = 4.0;  // 4 W throughout
    t.frames.push_back(f);
  }
  EXPECT_DOUBLE_EQ(trajectoryEnergy(t), 0.01 * (0.5 * (6 + 10) + 0.5 * (10 + 6)));
  EXPECT_EQ(trajectoryEnergy(Trajectory{}), 0.0);
}

}  // namespace
}  // namespace jump::planner
