// Leg kinematics: IK(FK(q)) = q over each leg's workspace, Jacobian against finite differences, and the
// sign conventions a wrong one of which breaks a leg.
#include <gtest/gtest.h>

#include <random>

#include "jump/leg_kinematics.h"

namespace jump {
namespace {

class KinematicsTest : public ::testing::Test {
 protected:
  RobotModel model = loadRobotModel(defaultRobotConfigPath());
  LegKinematics kin{model};
};

TEST_F(KinematicsTest, InverseOfForwardRecoversJointAnglesForEveryLeg) {
  std::mt19937 rng(7);
  int checked = 0;
  for (int leg = 0; leg < kNumLegs; ++leg) {
    for (int i = 0; i < 5000; ++i) {
      Vec3 q;
      for (int j = 0; j < 3; ++j)
        q[j] = std::uniform_real_distribution<double>(model.q_min[j], model.q_max[j])(rng);
      // The knee-backwards IK branch covers the workspace with the foot below the ab/ad axis (A > 0).
      const double A = model.thigh_link_length * std::cos(q[1]) + model.shank_link_length * std::cos(q[1] + q[2]);
      if (A < 0.02) continue;
      Vec3 q_back;
      ASSERT_TRUE(kin.inverse(leg, kin.footInBody(leg, q), &q_back)) << "leg " << leg << " q " << q.transpose();
      EXPECT_LT((q_back - q).norm(), 1e-9) << "leg " << legName(leg) << " q " << q.transpose();
      ++checked;
    }
  }
  EXPECT_GT(checked, 8000);
}

TEST_F(KinematicsTest, JacobianMatchesFiniteDifferences) {
  std::mt19937 rng(11);
  const double h = 1e-6;
  for (int leg = 0; leg < kNumLegs; ++leg) {
    for (int i = 0; i < 500; ++i) {
      Vec3 q;
      for (int j = 0; j < 3; ++j)
        q[j] = std::uniform_real_distribution<double>(model.q_min[j], model.q_max[j])(rng);
      const Mat3 J = kin.jacobian(leg, q);
      for (int j = 0; j < 3; ++j) {
        Vec3 dq = Vec3::Zero();
        dq[j] = h;
        const Vec3 col = (kin.footInBody(leg, q + dq) - kin.footInBody(leg, q - dq)) / (2 * h);
        EXPECT_LT((J.col(j) - col).norm(), 1e-7) << "leg " << leg << " joint " << j;
      }
    }
  }
}

TEST_F(KinematicsTest, StandPutsFeetUnderHipsOutsideTheAbadLinkWithKneesBehind) {
  for (int leg = 0; leg < kNumLegs; ++leg) {
    const Vec3 q = model.standJointAngles(leg);
    const Vec3 foot = kin.footInBody(leg, q);
    const Vec3 hip = model.hipOffset(leg);
    EXPECT_NEAR(foot.x(), hip.x(), 0.02) << legName(leg);
    EXPECT_NEAR(foot.y(), hip.y() + sideSign(leg) * model.abad_link_length, 1e-9) << legName(leg);
    EXPECT_LT(foot.z(), -0.25);
    // Mini Cheetah knees point backwards: the knee joint sits behind the hip pitch joint when standing.
    EXPECT_LT(kin.kneeInBody(leg, q).x(), hip.x()) << legName(leg);
  }
  EXPECT_GT(kin.footInBody(kFR, model.standJointAngles(kFR)).x(), 0);
  EXPECT_LT(kin.footInBody(kRL, model.standJointAngles(kRL)).x(), 0);
  EXPECT_LT(kin.footInBody(kFR, model.standJointAngles(kFR)).y(), 0);
  EXPECT_GT(kin.footInBody(kFL, model.standJointAngles(kFL)).y(), 0);
}

TEST_F(KinematicsTest, PositiveAbadRollsTheFootTowardPlusYOnEverySide) {
  // Rotation about +x moves a foot hanging below the hip toward +y: the same direction for both sides.
  for (int leg = 0; leg < kNumLegs; ++leg) {
    const Vec3 q = model.standJointAngles(leg);
    EXPECT_GT(kin.jacobian(leg, q)(1, 0), 0.2) << legName(leg);
  }
}

TEST_F(KinematicsTest, PositiveHipSwingsTheFootForward) {
  // Cheetah-Software convention (hip and knee turn about -y of B): the landing posture's "front hips
  // stand + 0.3" puts the front feet ahead of the hips.
  for (int leg = 0; leg < kNumLegs; ++leg) {
    const Vec3 q = model.standJointAngles(leg);
    EXPECT_GT(kin.footInBody(leg, q + Vec3(0, 0.3, 0)).x(), kin.footInBody(leg, q).x() + 0.05) << legName(leg);
  }
}

TEST_F(KinematicsTest, InverseWithPointsAgreesWithInverseAndForwardKinematics) {
  // The inner-loop IK returns q, the points and the Jacobian from its own sines and cosines: they must be
  // those of compute(q) and the same q as the plain IK, on every leg.
  std::mt19937 rng(5);
  int checked = 0;
  for (int leg = 0; leg < kNumLegs; ++leg) {
    for (int i = 0; i < 2000; ++i) {
      Vec3 q;
      for (int j = 0; j < 3; ++j)
        q[j] = std::uniform_real_distribution<double>(model.q_min[j], model.q_max[j])(rng);
      const double A = model.thigh_link_length * std::cos(q[1]) + model.shank_link_length * std::cos(q[1] + q[2]);
      if (A < 0.02) continue;
      const Vec3 foot = kin.footInBody(leg, q);
      Vec3 q_plain, q_fused;
      LegPoints fused, fk;
      double excess = -1;
      ASSERT_TRUE(kin.inverse(leg, foot, &q_plain));
      ASSERT_TRUE(kin.inverse(leg, foot, &q_fused, &fused, &excess));
      EXPECT_EQ(excess, 0.0);
      EXPECT_LT((q_fused - q_plain).norm(), 1e-12) << legName(leg) << " q " << q.transpose();
      EXPECT_LT((q_fused - q).norm(), 1e-9);
      kin.compute(leg, q_fused, &fk);
      EXPECT_LT((fused.foot - foot).norm(), 1e-12);
      EXPECT_LT((fused.knee - fk.knee).norm(), 1e-12);
      EXPECT_LT((fused.hip - fk.hip).norm(), 1e-12);
      EXPECT_EQ(fused.abad, model.hipOffset(leg));
      EXPECT_LT((fused.J - fk.J).norm(), 1e-12);
      EXPECT_LT((fk.J - kin.jacobian(leg, q_fused)).norm(), 1e-15);
      ++checked;
    }
  }
  EXPECT_GT(checked, 3000);
  // Out of reach: refused with the distance, q untouched.
  Vec3 q(1, 2, 3);
  LegPoints pts;
  double excess = 0;
  EXPECT_FALSE(kin.inverse(kFR, model.hipOffset(kFR) + Vec3(0, 0, -0.6), &q, &pts, &excess));
  EXPECT_EQ(q, Vec3(1, 2, 3));
  EXPECT_NEAR(excess, 0.6 - kin.maxReach(), 0.02);  // beyond the reach of the (nearly vertical) leg
}

TEST_F(KinematicsTest, OutOfReachIsRefused) {
  Vec3 q(1, 2, 3);
  EXPECT_FALSE(kin.inverse(kFR, model.hipOffset(kFR) + Vec3(0, 0, -0.6), &q));
  EXPECT_EQ(q, Vec3(1, 2, 3));
}

TEST_F(KinematicsTest, StaticStandTorquesHoldTheBodyUp) {
  // Virtual work: each foot pushes the ground with -f, f = m g / 4 up on the robot; tau = J^T (-f) in the
  // body frame. Knee torque must be negative? Check the sign by the work: a small knee extension raises the
  // body, so the joint torque must do positive work on the body for extension.
  const double fz = model.mass * model.gravity / 4;
  for (int leg = 0; leg < kNumLegs; ++leg) {
    const Vec3 q = model.standJointAngles(leg);
    const Mat3 J = kin.jacobian(leg, q);
    const Vec3 tau = J.transpose() * Vec3(0, 0, -fz);
    // Knee: increasing q2 folds the leg and raises the foot toward the body (J(2,2) > 0) ...
    EXPECT_GT(J(2, 2), 0);
    // ... so holding the body up needs a torque opposing folding: tau_knee < 0.
    EXPECT_LT(tau[2], -1.0) << legName(leg);
    // Magnitude sanity: about 26 N * 0.14 m lever.
    EXPECT_LT(std::abs(tau[2]), 10.0);
  }
}

}  // namespace
}  // namespace jump
