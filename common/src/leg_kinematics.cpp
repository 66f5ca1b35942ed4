#include "jump/leg_kinematics.h"

#include <cmath>

namespace jump {
namespace {
double wrapPi(double a) { return std::atan2(std::sin(a), std::cos(a)); }
}  // namespace

LegKinematics::LegKinematics(const RobotModel& model)
    : model_(model), l0_(model.abad_link_length), l1_(model.thigh_link_length), l2_(model.shank_link_length) {}

// Cheetah-Software LegController::computeLegJacobianAndPosition with positive link lengths. With
// A = L1 cos(q1) + L2 cos(q1 + q2) the leg's length along its own (rolled) downward axis:
//   x = L1 sin(q1) + L2 sin(q1 + q2)
//   y = s L0 cos(q0) + A sin(q0),   z = s L0 sin(q0) - A cos(q0),   s = side sign.
// So ab/ad turns about +x of B, while hip and knee turn about -y of B: a positive hip angle swings the
// foot forward, and at the stand (hip -0.8, knee +1.6) the knee sits behind the hip ("knees backwards").
// A MuJoCo model must give hip and knee the axis (0, -1, 0).
Vec3 LegKinematics::footInHipFrame(int leg, const Vec3& q) const {
  const double s = sideSign(leg);
  const double s0 = std::sin(q[0]), c0 = std::cos(q[0]);
  const double A = l1_ * std::cos(q[1]) + l2_ * std::cos(q[1] + q[2]);
  const double x = l1_ * std::sin(q[1]) + l2_ * std::sin(q[1] + q[2]);
  return Vec3(x, s * l0_ * c0 + A * s0, s * l0_ * s0 - A * c0);
}

Vec3 LegKinematics::footInBody(int leg, const Vec3& q) const {
  return model_.hipOffset(leg) + footInHipFrame(leg, q);
}

Vec3 LegKinematics::kneeInBody(int leg, const Vec3& q) const {
  const double s = sideSign(leg);
  const double s0 = std::sin(q[0]), c0 = std::cos(q[0]);
  const double A = l1_ * std::cos(q[1]);
  return model_.hipOffset(leg) + Vec3(l1_ * std::sin(q[1]), s * l0_ * c0 + A * s0, s * l0_ * s0 - A * c0);
}

Vec3 LegKinematics::hipPitchInBody(int leg, const Vec3& q) const {
  const double s = sideSign(leg);
  return model_.hipOffset(leg) + Vec3(0.0, s * l0_ * std::cos(q[0]), s * l0_ * std::sin(q[0]));
}

Mat3 LegKinematics::jacobian(int leg, const Vec3& q) const {
  const double s = sideSign(leg);
  const double s0 = std::sin(q[0]), c0 = std::cos(q[0]);
  const double s12 = std::sin(q[1] + q[2]), c12 = std::cos(q[1] + q[2]);
  const double A = l1_ * std::cos(q[1]) + l2_ * c12;
  const double x = l1_ * std::sin(q[1]) + l2_ * s12;  // dA/dq1 = -x
  Mat3 J;
  J(0, 0) = 0.0;
  J(0, 1) = A;
  J(0, 2) = l2_ * c12;
  J(1, 0) = -s * l0_ * s0 + A * c0;
  J(1, 1) = -x * s0;
  J(1, 2) = -l2_ * s12 * s0;
  J(2, 0) = s * l0_ * c0 + A * s0;
  J(2, 1) = x * c0;
  J(2, 2) = l2_ * s12 * c0;
  return J;
}

bool LegKinematics::inverse(int leg, const Vec3& foot_B, Vec3* q) const {
  const double s = sideSign(leg);
  const Vec3 p = foot_B - model_.hipOffset(leg);
  // Ab/ad: (y, z) = R(q0) (s L0, -A) with A >= 0 (foot below the hip pitch axis).
  const double A2 = p.y() * p.y() + p.z() * p.z() - l0_ * l0_;
  if (A2 < 0.0) return false;
  const double A = std::sqrt(A2);
  const double q0 = wrapPi(std::atan2(p.z(), p.y()) - std::atan2(-A, s * l0_));
  // Knee from the law of cosines, backwards branch (q2 >= 0).
  const double c2 = (A2 + p.x() * p.x() - l1_ * l1_ - l2_ * l2_) / (2.0 * l1_ * l2_);
  if (c2 > 1.0 || c2 < -1.0) return false;
  const double q2 = std::acos(c2);
  // Hip: (A, x) = R(q1) (L1 + L2 cos q2, L2 sin q2).
  const double q1 = wrapPi(std::atan2(p.x(), A) - std::atan2(l2_ * std::sin(q2), l1_ + l2_ * c2));
  *q = Vec3(q0, q1, q2);
  return true;
}

}  // namespace jump
