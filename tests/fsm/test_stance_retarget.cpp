// StanceRetarget: planted legs follow the planned body pose to the feet where they really are.
#include <gtest/gtest.h>

#include <cmath>

#include "jump/leg_kinematics.h"
#include "jump/robot_model.h"
#include "jump_fsm/stance_retarget.h"
#include "jump_fsm/state_estimator.h"

namespace jump::fsm {
namespace {

Vec3 legOf(const JointVector& v, int leg) { return Vec3(v[3 * leg], v[3 * leg + 1], v[3 * leg + 2]); }

struct StanceRetargetTest : ::testing::Test {
  RobotModel robot = loadRobotModel(defaultRobotConfigPath());
  LegKinematics kin{robot};

  // A kinematically consistent planned frame: B at p, attitude rpy, feet on the stand footprint shifted by
  // `feet_shift_W`, B moving at v and turning at omega (W), each foot pushing with force f (W).
  TrajectoryFrame frame(const Vec3& p, const Vec3& rpy, const Vec3& v, const Vec3& omega, const Vec3& f) const {
    TrajectoryFrame fr;
    fr.body_pos_W = p;
    fr.body_rpy = rpy;
    fr.body_vel_W = v;
    fr.body_omega_W = omega;
    const Mat3 R = rotationFromRpy(rpy);
    const JointVector stand = robot.standJointVector();
    const Vec3 stand_p(0, 0, robot.standHeight());
    for (int leg = 0; leg < kNumLegs; ++leg) {
      const Vec3 foot_W = stand_p + kin.footInBody(leg, legOf(stand, leg));
      Vec3 q;
      EXPECT_TRUE(kin.inverse(leg, R.transpose() * (foot_W - p), &q));
      for (int j = 0; j < kJointsPerLeg; ++j) fr.q[3 * leg + j] = q[j];
      fr.contact[leg] = 1;
      fr.foot_force_W[leg] = f;
      const Vec3 tau = kin.jacobian(leg, q).transpose() * (-(R.transpose() * f));
      // Joint speeds that keep the foot still in W (B moving at v, turning at omega).
      const Vec3 foot_B = R.transpose() * (foot_W - p);
      const Vec3 qd = kin.jacobian(leg, q).inverse() * (-R.transpose() * v - (R.transpose() * omega).cross(foot_B));
      for (int j = 0; j < kJointsPerLeg; ++j) fr.qd[3 * leg + j] = qd[j];
      for (int j = 0; j < kJointsPerLeg; ++j) fr.tau_ff[3 * leg + j] = tau[j];
    }
    return fr;
  }
  TrajectoryFrame first() const {
    return frame(Vec3(0, 0, robot.standHeight()), Vec3::Zero(), Vec3::Zero(), Vec3::Zero(), Vec3(0, 0, 25));
  }
};

TEST_F(StanceRetargetTest, FeetOnThePlannedFootprintLeaveThePlanUntouched) {
  const TrajectoryFrame f0 = first();
  StanceRetarget r;
  r.capture(kin, f0.q, Mat3::Identity(), f0, robot.standJointVector());
  TrajectoryFrame mid = frame(Vec3(0.03, 0.0, 0.33), Vec3(0, -0.3, 0), Vec3(0.5, 0, 1.2), Vec3(0, -4, 0),
                              Vec3(5, 0, 60));
  const TrajectoryFrame planned = mid;
  r.apply(kin, 0.2, &mid);
  for (int i = 0; i < kNumJoints; ++i) {
    EXPECT_NEAR(mid.q[i], planned.q[i], 1e-9) << i;
    EXPECT_NEAR(mid.tau_ff[i], planned.tau_ff[i], 1e-9) << i;
  }
}

TEST_F(StanceRetargetTest, APlansOwnLeanOnItsJointsIsKept) {
  // A refinement's push lean: every stance hip reference + 0.03 rad. Feet measured on the footprint: no change.
  TrajectoryFrame f0 = first();
  StanceRetarget r;
  r.capture(kin, f0.q, Mat3::Identity(), f0, robot.standJointVector());
  TrajectoryFrame mid = frame(Vec3(0.03, 0.0, 0.33), Vec3(0, -0.3, 0), Vec3(0.5, 0, 1.2), Vec3(0, -4, 0),
                              Vec3(5, 0, 60));
  for (int leg = 0; leg < kNumLegs; ++leg) mid.q[3 * leg + 1] += 0.03;
  const TrajectoryFrame leant = mid;
  r.apply(kin, 0.2, &mid);
  for (int i = 0; i < kNumJoints; ++i) EXPECT_NEAR(mid.q[i], leant.q[i], 1e-9) << i;
}

TEST_F(StanceRetargetTest, APlantedLegReachesTheMeasuredFootFromThePlannedBodyPose) {
  const TrajectoryFrame f0 = first();
  // The robot stands with its front-right foot 1 cm forward and 1 cm outward of the footprint.
  JointVector q_meas = f0.q;
  Vec3 q_fr;
  const Vec3 moved = kin.footInBody(0, legOf(f0.q, 0)) + Vec3(0.01, -0.01, 0);
  ASSERT_TRUE(kin.inverse(0, moved, &q_fr));
  for (int j = 0; j < kJointsPerLeg; ++j) q_meas[j] = q_fr[j];
  StanceRetarget r;
  r.capture(kin, q_meas, Mat3::Identity(), f0, robot.standJointVector());

  const Vec3 v(0.4, 0, 1.0), omega(0, -5, 0);
  TrajectoryFrame mid = frame(Vec3(0.02, 0.0, 0.32), Vec3(0, -0.25, 0), v, omega, Vec3(0, 0, 50));
  const TrajectoryFrame planned = mid;
  r.apply(kin, 0.2, &mid);
  const Mat3 R = rotationFromRpy(mid.body_rpy);
  const Vec3 foot_W = mid.body_pos_W + R * kin.footInBody(0, legOf(mid.q, 0));
  const Vec3 measured_W = f0.body_pos_W + moved;
  EXPECT_NEAR((foot_W - measured_W).norm(), 0.0, 1e-9);
  // The other legs stood where planned: their joints are the plan's.
  for (int i = 3; i < kNumJoints; ++i) EXPECT_NEAR(mid.q[i], planned.q[i], 1e-9) << i;
  // The joint speeds keep the foot still in W: B's velocity plus omega x (foot - B) cancels J qd.
  const Vec3 foot_vel_W = v + omega.cross(R * kin.footInBody(0, legOf(mid.q, 0))) +
                          R * (kin.jacobian(0, legOf(mid.q, 0)) * legOf(mid.qd, 0));
  EXPECT_NEAR(foot_vel_W.norm(), 0.0, 1e-9);
  // The same planned force on the ground through the new Jacobian.
  const Vec3 tau = kin.jacobian(0, legOf(mid.q, 0)).transpose() * (-(R.transpose() * mid.foot_force_W[0]));
  for (int j = 0; j < kJointsPerLeg; ++j) EXPECT_NEAR(mid.tau_ff[j], tau[j], 1e-9) << j;
}

TEST_F(StanceRetargetTest, AfterLiftOffTheCorrectionFadesWithTheReleaseTime) {
  const TrajectoryFrame f0 = first();
  JointVector q_meas = f0.q;
  q_meas[7] += 0.05;  // rear-right hip
  StanceRetarget r;
  r.configure(0.05);
  r.capture(kin, q_meas, Mat3::Identity(), f0, robot.standJointVector());
  TrajectoryFrame stance = f0;
  r.apply(kin, 0.1, &stance);
  const double offset = stance.q[7] - f0.q[7];
  EXPECT_GT(std::abs(offset), 0.01);
  TrajectoryFrame lifted = f0;
  for (auto& c : lifted.contact) c = 0;
  r.apply(kin, 0.3, &lifted);  // the lift-off is seen here
  EXPECT_NEAR(lifted.q[7] - f0.q[7], offset, 1e-12);
  TrajectoryFrame later = lifted;
  later.q = f0.q;
  later.qd = f0.qd;
  r.apply(kin, 0.35, &later);
  EXPECT_NEAR(later.q[7] - f0.q[7], offset * std::exp(-1.0), 1e-12);
  EXPECT_NEAR(later.qd[7] - f0.qd[7], -offset * std::exp(-1.0) / 0.05, 1e-9);
}

}  // namespace
}  // namespace jump::fsm
