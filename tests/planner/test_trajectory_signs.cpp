// The feed-forward torque sign chain, end to end for every family and all four legs (the mirrored partner legs
// FL / RR of the sagittal families and the frontal and yaw families included): plan -> trajectory -> file ->
// decoded frames. In every frame tau_ff of each leg must be J(q)^T (-R^T f_W), with f_W the ground's force on
// the foot in W, R = R(rpy) body -> world, and J from common's LegKinematics (the one the controller uses);
// in flight f_W and tau_ff are zero, and a planted foot stays where it is in W. A flipped force, R for R^T,
// swapped legs or a broken ab/ad mirror all fail it.
#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include "jump/leg_kinematics.h"
#include "jump/rotation.h"
#include "jump/trajectory.h"
#include "jump_planner/plan.h"
#include "planner_test_support.h"

namespace jump::planner {
namespace {

class TrajectorySigns : public ::testing::TestWithParam<int> {};

TEST_P(TrajectorySigns, FeedForwardIsJTransposeOfTheForceOnTheGroundInBForEveryLeg) {
  const JumpFamily family = static_cast<JumpFamily>(GetParam());
  PlanOptions o;
  // The signs hold for any design (this one need not be feasible: its normal forces may pull), and a short
  // search keeps the legs within reach.
  o.budget = 6000;
  o.seed = 3;
  o.threads = 1;
  o.keep_infeasible_trajectory = true;
  const PlanResult plan = planJump(test::robot(), test::config(), defaultTask(family), o);
  ASSERT_FALSE(plan.trajectory.frames.empty()) << familyName(family);
  const Trajectory t = decodeTrajectory(encodeTrajectory(plan.trajectory), "signs.traj");
  const LegKinematics kin(test::robot());
  std::array<Vec3, kNumLegs> planted{};
  std::array<bool, kNumLegs> have_planted{};
  int stance_checks = 0, flight_checks = 0;
  for (const TrajectoryFrame& f : t.frames) {
    const Mat3 R = rotationFromRpy(f.body_rpy);
    for (int leg = 0; leg < kNumLegs; ++leg) {
      const Vec3 q(f.q[3 * leg], f.q[3 * leg + 1], f.q[3 * leg + 2]);
      const Vec3 tau(f.tau_ff[3 * leg], f.tau_ff[3 * leg + 1], f.tau_ff[3 * leg + 2]);
      const Vec3 expected = kin.jacobian(leg, q).transpose() * (-(R.transpose() * f.foot_force_W[leg]));
      const double scale = 1.0 + f.foot_force_W[leg].norm();
      EXPECT_LT((tau - expected).norm(), 1e-6 * scale)
          << familyName(family) << " " << legName(leg) << " t " << f.t << ": tau " << tau.transpose() << " vs "
          << expected.transpose();
      if (f.contact[leg]) {
        // A planted foot stays put in W (the planner's feet are fixed points in stance).
        const Vec3 foot_W = f.body_pos_W + R * kin.footInBody(leg, q);
        if (!have_planted[leg]) planted[leg] = foot_W, have_planted[leg] = true;
        EXPECT_LT((foot_W - planted[leg]).norm(), 2e-3) << familyName(family) << " " << legName(leg) << " t " << f.t;
        ++stance_checks;
      } else {
        EXPECT_EQ(f.foot_force_W[leg], Vec3::Zero()) << familyName(family) << " " << legName(leg) << " t " << f.t;
        EXPECT_LT(tau.norm(), 1e-12) << familyName(family) << " " << legName(leg) << " t " << f.t;
        ++flight_checks;
      }
    }
  }
  EXPECT_GT(stance_checks, 40);
  EXPECT_GT(flight_checks, 40);
}

INSTANTIATE_TEST_SUITE_P(Families, TrajectorySigns, ::testing::Range(0, kNumFamilies),
                         [](const ::testing::TestParamInfo<int>& i) {
                           return std::string(familyName(static_cast<JumpFamily>(i.param)));
                         });

}  // namespace
}  // namespace jump::planner
