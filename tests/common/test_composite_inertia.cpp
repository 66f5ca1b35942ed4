// Composite inertia: the stand reproduces paper Table I; tucking the legs lowers the pitch inertia; the CoM
// moves with the legs.
#include <gtest/gtest.h>

#include "jump/composite_inertia.h"

namespace jump {
namespace {

TEST(CompositeInertia, StandMatchesPaperTableOne) {
  const RobotModel m = loadRobotModel(defaultRobotConfigPath());
  const Mat3 I = compositeInertia(m, m.standJointVector());
  EXPECT_NEAR(I(0, 0), 0.07, 1e-9);
  EXPECT_NEAR(I(1, 1), 0.26, 1e-9);
  EXPECT_NEAR(I(2, 2), 0.242, 1e-9);
  // Left-right symmetric stand: no products of inertia with y.
  EXPECT_NEAR(I(0, 1), 0, 1e-12);
  EXPECT_NEAR(I(1, 2), 0, 1e-12);
  const Mat3 T = trunkInertia(m);
  EXPECT_GT(T.diagonal().minCoeff(), 0.0);
}

TEST(CompositeInertia, TuckedLegsSpinFasterAndExtendedLegsSlower) {
  const RobotModel m = loadRobotModel(defaultRobotConfigPath());
  JointVector tuck = m.standJointVector(), extended = m.standJointVector();
  for (int leg = 0; leg < kNumLegs; ++leg) {
    tuck[leg * 3 + 2] = 2.6;      // knees folded
    extended[leg * 3 + 2] = 0.4;  // knees nearly straight
  }
  const double stand = compositeInertia(m, m.standJointVector())(1, 1);
  EXPECT_LT(compositeInertia(m, tuck)(1, 1), stand - 0.005);
  EXPECT_GT(compositeInertia(m, extended)(1, 1), stand + 0.005);
}

TEST(CompositeInertia, LegsHangBelowTheTrunkCentre) {
  const RobotModel m = loadRobotModel(defaultRobotConfigPath());
  const Vec3 c = compositeComOffset(m, m.standJointVector());
  EXPECT_LT(c.z(), -0.01);
  EXPECT_NEAR(c.y(), 0.0, 1e-12);
}

}  // namespace
}  // namespace jump
