// rpy (ZYX) <-> rotation: elementary axes and signs, the composition order, the round trip, continuous angles.
#include <gtest/gtest.h>

#include <cmath>

#include "jump/rotation.h"

namespace jump {
namespace {

Mat3 rx(double a) {
  Mat3 R;
  R << 1, 0, 0, 0, std::cos(a), -std::sin(a), 0, std::sin(a), std::cos(a);
  return R;
}
Mat3 ry(double a) {
  Mat3 R;
  R << std::cos(a), 0, std::sin(a), 0, 1, 0, -std::sin(a), 0, std::cos(a);
  return R;
}
Mat3 rz(double a) {
  Mat3 R;
  R << std::cos(a), -std::sin(a), 0, std::sin(a), std::cos(a), 0, 0, 0, 1;
  return R;
}

TEST(Rotation, EachAngleTurnsAboutItsOwnAxisRightHanded) {
  EXPECT_TRUE(rotationFromRpy(Vec3(0.4, 0, 0)).isApprox(rx(0.4), 1e-15));
  EXPECT_TRUE(rotationFromRpy(Vec3(0, 0.4, 0)).isApprox(ry(0.4), 1e-15));
  EXPECT_TRUE(rotationFromRpy(Vec3(0, 0, 0.4)).isApprox(rz(0.4), 1e-15));
  // A negative pitch lifts the nose (x of B points up in W); a positive roll lifts the left side (y of B up).
  EXPECT_GT((rotationFromRpy(Vec3(0, -0.3, 0)) * Vec3::UnitX()).z(), 0.2);
  EXPECT_GT((rotationFromRpy(Vec3(0.3, 0, 0)) * Vec3::UnitY()).z(), 0.2);
}

TEST(Rotation, TheOrderIsYawThenPitchThenRollOfTheBodyToWorldRotation) {
  const Vec3 rpy(0.3, -0.5, 1.2);
  const Mat3 R = rotationFromRpy(rpy);
  EXPECT_TRUE(R.isApprox(rz(1.2) * ry(-0.5) * rx(0.3), 1e-14));
  EXPECT_FALSE(R.isApprox(rx(0.3) * ry(-0.5) * rz(1.2), 1e-3));
  EXPECT_NEAR(R.determinant(), 1.0, 1e-14);
}

TEST(Rotation, RpyFromRotationInvertsItWithinThePrincipalRanges) {
  for (double roll : {-3.0, -1.0, 0.0, 0.7, 3.1})
    for (double pitch : {-1.5, -0.4, 0.0, 0.9, 1.5})
      for (double yaw : {-3.1, -0.2, 0.0, 2.0, 3.0}) {
        const Vec3 rpy(roll, pitch, yaw);
        EXPECT_TRUE(rpyFromRotation(rotationFromRpy(rpy)).isApprox(rpy, 1e-9)) << rpy.transpose();
      }
}

TEST(Rotation, ContinuousAnglesAreTheSameRotationAsTheirPrincipalValues) {
  // A back flip ends at pitch -2 pi, a left flip at roll -2 pi: upright again.
  EXPECT_TRUE(rotationFromRpy(Vec3(0, -2 * M_PI, 0)).isApprox(Mat3::Identity(), 1e-14));
  EXPECT_TRUE(rotationFromRpy(Vec3(-2 * M_PI, 0, 0)).isApprox(Mat3::Identity(), 1e-14));
  EXPECT_TRUE(rpyFromRotation(rotationFromRpy(Vec3(0.1, -2 * M_PI + 0.2, 2 * M_PI + 0.3)))
                  .isApprox(Vec3(0.1, 0.2, 0.3), 1e-12));
}

}  // namespace
}  // namespace jump
