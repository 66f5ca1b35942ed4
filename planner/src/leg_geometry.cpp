#include "leg_geometry.h"

#include <cmath>

namespace jump::planner {

LegGeometry::LegGeometry(const RobotModel& model)
    : hip_abs_(model.hip_offset_abs),
      l0_(model.abad_link_length),
      l1_(model.thigh_link_length),
      l2_(model.shank_link_length) {}

void LegGeometry::compute(int leg, const Vec3& q, LegPoints* o, const Vec3* qd) const {
  const double s = sideSign(leg);
  const Vec3 H(frontSign(leg) * hip_abs_.x(), s * hip_abs_.y(), hip_abs_.z());
  const double s0 = std::sin(q[0]), c0 = std::cos(q[0]);
  const double s1 = std::sin(q[1]), c1 = std::cos(q[1]);
  const double s12 = std::sin(q[1] + q[2]), c12 = std::cos(q[1] + q[2]);
  const double A1 = l1_ * c1, x1 = l1_ * s1;
  const double A = A1 + l2_ * c12, x = x1 + l2_ * s12;
  o->abad = H;
  o->hip = H + Vec3(0.0, s * l0_ * c0, s * l0_ * s0);
  o->knee = H + Vec3(x1, s * l0_ * c0 + A1 * s0, s * l0_ * s0 - A1 * c0);
  o->foot = H + Vec3(x, s * l0_ * c0 + A * s0, s * l0_ * s0 - A * c0);
  Mat3& J = o->J;
  J(0, 0) = 0.0;
  J(0, 1) = A;
  J(0, 2) = l2_ * c12;
  J(1, 0) = -s * l0_ * s0 + A * c0;
  J(1, 1) = -x * s0;
  J(1, 2) = -l2_ * s12 * s0;
  J(2, 0) = s * l0_ * c0 + A * s0;
  J(2, 1) = x * c0;
  J(2, 2) = l2_ * s12 * c0;
  if (qd) {
    const double w0 = (*qd)[0], w1 = (*qd)[1];
    o->hip_vel = Vec3(0.0, -s * l0_ * s0 * w0, s * l0_ * c0 * w0);
    const double dA1 = -x1 * w1, dx1 = A1 * w1;
    o->knee_vel = Vec3(dx1, -s * l0_ * s0 * w0 + dA1 * s0 + A1 * c0 * w0,
                       s * l0_ * c0 * w0 - dA1 * c0 + A1 * s0 * w0);
    o->foot_vel = J * (*qd);
  }
}

bool LegGeometry::inverse(int leg, const Vec3& foot_B, Vec3* q, double* excess) const {
  const double s = sideSign(leg);
  const Vec3 H(frontSign(leg) * hip_abs_.x(), s * hip_abs_.y(), hip_abs_.z());
  const Vec3 p = foot_B - H;
  *excess = 0.0;
  const double A2 = p.y() * p.y() + p.z() * p.z() - l0_ * l0_;
  if (A2 < 0.0) {
    *excess = l0_ - std::sqrt(p.y() * p.y() + p.z() * p.z()) + 1e-6;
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
  const double q0 = std::atan2(p.z(), p.y()) - std::atan2(-A, s * l0_);
  const double q2 = std::acos(c2);
  const double q1 = std::atan2(p.x(), A) - std::atan2(l2_ * std::sin(q2), l1_ + l2_ * c2);
  auto wrap = [](double a) { return a > M_PI ? a - 2 * M_PI : a < -M_PI ? a + 2 * M_PI : a; };
  *q = Vec3(wrap(q0), wrap(q1), q2);
  return true;
}

}  // namespace jump::planner
