#include "jump/srb_dynamics.h"

namespace jump {
namespace {

Mat3 skew(const Vec3& w) {
  Mat3 S;
  S << 0, -w.z(), w.y(), w.z(), 0, -w.x(), -w.y(), w.x(), 0;
  return S;
}

// Rotation exp(skew(w) dt), Rodrigues.
Mat3 expRotation(const Vec3& w, double dt) {
  const double angle = w.norm() * dt;
  if (angle < 1e-12) return Mat3::Identity() + skew(w * dt);
  return Eigen::AngleAxisd(angle, w.normalized()).toRotationMatrix();
}

struct Derivative {
  Vec3 vel, acc, omega, alpha;
};

Derivative derivative(const SrbParams& p, const RigidBodyState& s, const std::vector<PointForce>& f) {
  Derivative d;
  d.vel = s.vel_W;
  d.omega = s.omega_W;
  srbAccelerations(p, s, f, &d.acc, &d.alpha);
  return d;
}

RigidBodyState advanceState(const RigidBodyState& s, const Derivative& d, double dt) {
  RigidBodyState n;
  n.pos_W = s.pos_W + d.vel * dt;
  n.vel_W = s.vel_W + d.acc * dt;
  n.omega_W = s.omega_W + d.alpha * dt;
  n.R_WB = expRotation(d.omega, dt) * s.R_WB;
  return n;
}

}  // namespace

void srbAccelerations(const SrbParams& p, const RigidBodyState& s, const std::vector<PointForce>& forces,
                      Vec3* acc_W, Vec3* alpha_W) {
  Vec3 f_sum = Vec3::Zero(), torque = Vec3::Zero();
  for (const auto& f : forces) {
    f_sum += f.force_W;
    torque += (f.point_W - s.pos_W).cross(f.force_W);  // lever arm from CoM to foot
  }
  *acc_W = f_sum / p.mass - Vec3(0, 0, p.gravity);
  // d(I w)/dt = I w' + w x (I w) = torque, with I = R I_B R^T.
  const Mat3 I_W = s.R_WB * p.inertia_B * s.R_WB.transpose();
  *alpha_W = I_W.ldlt().solve(torque - s.omega_W.cross(I_W * s.omega_W));
}

RigidBodyState srbStepRk4(const SrbParams& p, const RigidBodyState& s, const std::vector<PointForce>& forces,
                          double dt) {
  return srbStepRk4(p, s, forces, forces, forces, dt);
}

RigidBodyState srbStepRk4(const SrbParams& p, const RigidBodyState& s, const std::vector<PointForce>& f_start,
                          const std::vector<PointForce>& f_mid, const std::vector<PointForce>& f_end, double dt) {
  const Derivative k1 = derivative(p, s, f_start);
  const Derivative k2 = derivative(p, advanceState(s, k1, dt / 2), f_mid);
  const Derivative k3 = derivative(p, advanceState(s, k2, dt / 2), f_mid);
  const Derivative k4 = derivative(p, advanceState(s, k3, dt), f_end);
  Derivative k;
  k.vel = (k1.vel + 2 * k2.vel + 2 * k3.vel + k4.vel) / 6;
  k.acc = (k1.acc + 2 * k2.acc + 2 * k3.acc + k4.acc) / 6;
  k.omega = (k1.omega + 2 * k2.omega + 2 * k3.omega + k4.omega) / 6;
  k.alpha = (k1.alpha + 2 * k2.alpha + 2 * k3.alpha + k4.alpha) / 6;
  RigidBodyState n = advanceState(s, k, dt);
  // Re-orthonormalise the rotation against drift.
  Eigen::Quaterniond q(n.R_WB);
  n.R_WB = q.normalized().toRotationMatrix();
  return n;
}

Vec3 srbAngularMomentum(const SrbParams& p, const RigidBodyState& s) {
  return s.R_WB * p.inertia_B * s.R_WB.transpose() * s.omega_W;
}

double planarMoment(Plane plane, const Vec2& r, const Vec2& f) {
  // r = (r_u, r_z), f = (f_u, f_z).
  if (plane == Plane::kSagittal) return r.y() * f.x() - r.x() * f.y();  // (r x f)_y
  return r.x() * f.y() - r.y() * f.x();                                 // (r x f)_x with u = y
}

Eigen::Vector3d planarAccelerations(const PlanarSrbParams& p, const PlanarState& s,
                                    const std::vector<PlanarForce>& forces) {
  Vec2 f_sum = Vec2::Zero();
  double moment = 0;
  for (const auto& f : forces) {
    f_sum += f.force;
    moment += planarMoment(p.plane, f.point - Vec2(s.u, s.z), f.force);
  }
  return Eigen::Vector3d(f_sum.x() / p.mass, f_sum.y() / p.mass - p.gravity, moment / p.inertia);
}

PlanarState planarStepRk4(const PlanarSrbParams& p, const PlanarState& s, const std::vector<PlanarForce>& forces,
                          double dt) {
  auto deriv = [&](const PlanarState& x) {
    Eigen::Matrix<double, 6, 1> d;
    const Eigen::Vector3d a = planarAccelerations(p, x, forces);
    d << x.du, x.dz, x.dtheta, a[0], a[1], a[2];
    return d;
  };
  auto add = [](const PlanarState& x, const Eigen::Matrix<double, 6, 1>& d, double h) {
    PlanarState n;
    n.u = x.u + h * d[0];
    n.z = x.z + h * d[1];
    n.theta = x.theta + h * d[2];
    n.du = x.du + h * d[3];
    n.dz = x.dz + h * d[4];
    n.dtheta = x.dtheta + h * d[5];
    return n;
  };
  const auto k1 = deriv(s);
  const auto k2 = deriv(add(s, k1, dt / 2));
  const auto k3 = deriv(add(s, k2, dt / 2));
  const auto k4 = deriv(add(s, k3, dt));
  return add(s, (k1 + 2 * k2 + 2 * k3 + k4) / 6, dt);
}

}  // namespace jump
