// Validation of a plan (paper III-B invariant, DESIGN.md section 4): integrate the rigid-body equations
// forward from the stand with the planned GRFs and compare with the planned touchdown pose.
#include <cmath>

#include "jump/srb_dynamics.h"
#include "plan_outputs.h"

namespace jump::planner {
namespace {

double flightRateAt(const TaskSetup& s, const DecodedPlan& p, double L, double t) {
  std::array<Vec3, kNumLegs> q{}, qd{};
  for (int leg = 0; leg < kNumLegs; ++leg)
    if (!s.planar() || leg == kFR || leg == kRL) p.swing[leg].eval(t, &q[leg], &qd[leg]);
  double I, h;
  compositeAboutNormal(s, q, qd, &I, &h);
  return (L - h) / I;
}

Mat3 expRotation(const Vec3& w, double dt) {
  const double angle = w.norm() * dt;
  if (angle < 1e-14) return Mat3::Identity();
  return Eigen::AngleAxisd(angle, w.normalized()).toRotationMatrix();
}

struct Deriv {
  Vec3 vel, acc, omega, alpha;
};

Deriv deriv(const SrbParams& prm, const RigidBodyState& x, const std::vector<PointForce>& f) {
  Deriv d;
  d.vel = x.vel_W;
  d.omega = x.omega_W;
  srbAccelerations(prm, x, f, &d.acc, &d.alpha);
  return d;
}

RigidBodyState advance(const RigidBodyState& x, const Deriv& d, double h) {
  RigidBodyState n;
  n.pos_W = x.pos_W + h * d.vel;
  n.vel_W = x.vel_W + h * d.acc;
  n.omega_W = x.omega_W + h * d.alpha;
  n.R_WB = expRotation(d.omega, h) * x.R_WB;
  return n;
}

// RK4 with forces that vary over the step (f0 at t, fm at t + h/2, f1 at t + h).
RigidBodyState rk4Step(const SrbParams& prm, const RigidBodyState& x, std::vector<PointForce> f0,
                       std::vector<PointForce> fm, std::vector<PointForce> f1, double h) {
  const Deriv k1 = deriv(prm, x, f0);
  const Deriv k2 = deriv(prm, advance(x, k1, h / 2), fm);
  const Deriv k3 = deriv(prm, advance(x, k2, h / 2), fm);
  const Deriv k4 = deriv(prm, advance(x, k3, h), f1);
  Deriv k;
  k.vel = (k1.vel + 2 * k2.vel + 2 * k3.vel + k4.vel) / 6;
  k.acc = (k1.acc + 2 * k2.acc + 2 * k3.acc + k4.acc) / 6;
  k.omega = (k1.omega + 2 * k2.omega + 2 * k3.omega + k4.omega) / 6;
  k.alpha = (k1.alpha + 2 * k2.alpha + 2 * k3.alpha + k4.alpha) / 6;
  RigidBodyState n = advance(x, k, h);
  n.R_WB = Eigen::Quaterniond(n.R_WB).normalized().toRotationMatrix();
  return n;
}

}  // namespace

Resimulation resimulate(const TaskSetup& s, const DecodedPlan& p) {
  Resimulation out;
  SrbParams prm;
  prm.mass = s.mass;
  prm.inertia_B = s.robot.body_inertia_B.asDiagonal();
  prm.gravity = s.gravity;
  RigidBodyState x;
  x.pos_W = Vec3(0, 0, s.stand_z);
  const double dt = s.config->final_dt;
  std::vector<PointForce> forces;
  std::vector<Sample> mid;
  // Stance: phase by phase so the steps end exactly on T1 and T2. Classic RK4 on common's
  // srbAccelerations with the planned per-foot GRFs evaluated at each stage's time (t, t + h/2, t + h).
  double t = 0;
  for (const double d : {p.d1, p.d2}) {
    const int n = std::max(1, static_cast<int>(std::ceil(d / dt - 1e-9)));
    const double h = d / n;
    std::vector<double> times(2 * n + 1);
    for (int k = 0; k <= 2 * n; ++k) times[k] = std::min(t + 0.5 * k * h, t + d - 1e-12 * (k == 2 * n));
    rollout(s, p, times, &mid);
    auto forcesAt = [&](int k) {
      forces.clear();
      for (int leg = 0; leg < kNumLegs; ++leg)
        if (mid[k].contact[leg] || mid[k].force_W[leg].squaredNorm() > 0)
          forces.push_back({s.foot_W[leg], mid[k].force_W[leg]});
      return forces;
    };
    for (int k = 0; k < n; ++k) x = rk4Step(prm, x, forcesAt(2 * k), forcesAt(2 * k + 1), forcesAt(2 * k + 2), h);
    t += d;
    const PlanarState& planned = t < p.T2 - 1e-12 ? p.s1 : p.s2;
    out.max_position_error_m = std::max(out.max_position_error_m, (x.pos_W - bodyPosition(s, planned)).norm());
  }
  // Rotation about the family's axis at take-off, unwrapped next to the plan's; tilt off the axis.
  // Rotation vector (log map) of the planned-vs-simulated take-off orientation.
  const Eigen::Quaterniond qrel(Eigen::AngleAxisd(p.s2.theta, s.normal_W).toRotationMatrix().transpose() * x.R_WB);
  const double vn = qrel.vec().norm();
  const Vec3 axis_part = vn < 1e-15 ? Vec3(Vec3::Zero())
                                    : Vec3(qrel.vec() * (2.0 * std::atan2(vn, qrel.w()) / vn));
  const double about = axis_part.dot(s.normal_W);
  const double tilt = (axis_part - about * s.normal_W).norm();
  double theta = p.s2.theta + about;
  const double rate_sim = x.omega_W.dot(s.normal_W);
  // Flight: L from the re-simulated take-off rate in the lift-off posture, then (L - h) / I by RK4.
  double I2, h2;
  {
    std::array<Vec3, kNumLegs> q{}, qd{};
    for (int leg = 0; leg < kNumLegs; ++leg)
      if (!s.planar() || leg == kFR || leg == kRL) p.swing[leg].eval(p.T2, &q[leg], &qd[leg]);
    compositeAboutNormal(s, q, qd, &I2, &h2);
  }
  const double L = I2 * rate_sim + h2;
  const int n = std::max(1, static_cast<int>(std::ceil(p.d3 / dt - 1e-9)));
  const double h = p.d3 / n;
  forces.clear();
  for (int k = 0; k < n; ++k) {
    const double t0 = p.T2 + k * h;
    const double k1 = flightRateAt(s, p, L, t0), k2 = flightRateAt(s, p, L, t0 + 0.5 * h),
                 k4 = flightRateAt(s, p, L, t0 + h);
    theta += h * (k1 + 4 * k2 + k4) / 6.0;  // RK4 of a time-only right-hand side
    x = srbStepRk4(prm, x, forces, h);     // ballistic translation
  }
  const Vec3 target = s.u3 * s.axis_u_W + Vec3(0, 0, s.z3);
  out.landing_position_error_m = (x.pos_W - (s.planar() ? target : Vec3(0, 0, s.z3))).norm();
  out.landing_orientation_error_rad = std::abs(theta - s.theta3) + tilt;
  return out;
}

}  // namespace jump::planner
