#include "jump/leg_kinematics.h"

#include <algorithm>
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
  LegPoints p;
  compute(leg, q, &p);
  return p.knee;
}

Vec3 LegKinematics::hipPitchInBody(int leg, const Vec3& q) const {
  const double s = sideSign(leg);
  return model_.hipOffset(leg) + Vec3(0.0, s * l0_ * std::cos(q[0]), s * l0_ * std::sin(q[0]));
}

Mat3 LegKinematics::jacobian(int leg, const Vec3& q) const {
  LegPoints p;
  compute(leg, q, &p);
  return p.J;
}

namespace {
// Points and Jacobian from the sines and cosines of q0, q1 and q1 + q2 (the formulas of footInHipFrame;
// dA/dq1 = -x).
void fillPoints(double s, const Vec3& H, double l0, double l1, double l2, double s0, double c0, double s1, double c1,
                double s12, double c12, LegPoints* o) {
  const double A1 = l1 * c1, x1 = l1 * s1;
  const double A = A1 + l2 * c12, x = x1 + l2 * s12;
  o->abad = H;
  o->hip = H + Vec3(0.0, s * l0 * c0, s * l0 * s0);
  o->knee = H + Vec3(x1, s * l0 * c0 + A1 * s0, s * l0 * s0 - A1 * c0);
  o->foot = H + Vec3(x, s * l0 * c0 + A * s0, s * l0 * s0 - A * c0);
  Mat3& J = o->J;
  J(0, 0) = 0.0;
  J(0, 1) = A;
  J(0, 2) = l2 * c12;
  J(1, 0) = -s * l0 * s0 + A * c0;
  J(1, 1) = -x * s0;
  J(1, 2) = -l2 * s12 * s0;
  J(2, 0) = s * l0 * c0 + A * s0;
  J(2, 1) = x * c0;
  J(2, 2) = l2 * s12 * c0;
}
}  // namespace

void LegKinematics::compute(int leg, const Vec3& q, LegPoints* o, const Vec3* qd) const {
  const double s = sideSign(leg);
  const double s0 = std::sin(q[0]), c0 = std::cos(q[0]);
  const double s1 = std::sin(q[1]), c1 = std::cos(q[1]);
  const double s12 = std::sin(q[1] + q[2]), c12 = std::cos(q[1] + q[2]);
  fillPoints(s, model_.hipOffset(leg), l0_, l1_, l2_, s0, c0, s1, c1, s12, c12, o);
  if (qd) {
    const double w0 = (*qd)[0], w1 = (*qd)[1];
    const double A1 = l1_ * c1, x1 = l1_ * s1;
    o->hip_vel = Vec3(0.0, -s * l0_ * s0 * w0, s * l0_ * c0 * w0);
    const double dA1 = -x1 * w1, dx1 = A1 * w1;
    o->knee_vel = Vec3(dx1, -s * l0_ * s0 * w0 + dA1 * s0 + A1 * c0 * w0,
                       s * l0_ * c0 * w0 - dA1 * c0 + A1 * s0 * w0);
    o->foot_vel = o->J * (*qd);
  }
}

bool LegKinematics::inverse(int leg, const Vec3& foot_B, Vec3* q, LegPoints* o, double* excess) const {
  const double s = sideSign(leg);
  const Vec3 H = model_.hipOffset(leg);
  const Vec3 p = foot_B - H;
  *excess = 0.0;
  const double ryz2 = p.y() * p.y() + p.z() * p.z();
  const double A2 = ryz2 - l0_ * l0_;
  if (A2 < 0.0) {
    *excess = l0_ - std::sqrt(ryz2) + 1e-6;
    return false;
  }
  const double A = std::sqrt(A2);
  const double r2 = A2 + p.x() * p.x();
  const double c2 = (r2 - l1_ * l1_ - l2_ * l2_) / (2.0 * l1_ * l2_);
  if (c2 > 1.0 || c2 < -1.0) {
    const double r = std::sqrt(r2);
    *excess = (c2 > 1.0 ? r - (l1_ + l2_) : std::abs(l1_ - l2_) - r) + 1e-6;
    return false;
  }
  // Ab/ad: (y, z) = R(q0) (s L0, -A), so cos q0 = (s L0 y - A z) / (y^2 + z^2), sin q0 = (A y + s L0 z) / (..).
  const double c0 = (s * l0_ * p.y() - A * p.z()) / ryz2, s0 = (A * p.y() + s * l0_ * p.z()) / ryz2;
  // Knee from the law of cosines, backwards branch (q2 in [0, pi]).
  const double s2 = std::sqrt(std::max(0.0, 1.0 - c2 * c2));
  // Hip: (A, x) = R(q1) (u, w) with u = L1 + L2 cos q2, w = L2 sin q2 (u^2 + w^2 = A^2 + x^2).
  const double u = l1_ + l2_ * c2, w = l2_ * s2, n = u * u + w * w;
  const double c1 = (u * A + w * p.x()) / n, s1 = (u * p.x() - w * A) / n;
  *q = Vec3(std::atan2(s0, c0), std::atan2(s1, c1), std::atan2(s2, c2));
  fillPoints(s, H, l0_, l1_, l2_, s0, c0, s1, c1, s1 * c2 + c1 * s2, c1 * c2 - s1 * s2, o);
  return true;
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
