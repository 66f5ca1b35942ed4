// Validation of a plan (paper III-B invariant, docs/formulation.md): integrate the rigid-body equations
// forward from the stand with the planned GRFs and compare with the planned touchdown pose.
#include <cmath>

#include "jump/srb_dynamics.h"
#include "formulation/plan_outputs.h"

namespace jump::planner {
Resimulation resimulate(const TaskSetup& s, const DecodedPlan& p) {
  Resimulation out;
  SrbParams prm;
  prm.mass = s.mass;
  prm.inertia_B = s.robot.body_inertia_B.asDiagonal();
  prm.gravity = s.gravity;
  RigidBodyState x;
  x.pos_W = Vec3(0, 0, s.stand_z);
  const double dt = s.config->final_dt;
  std::vector<PointForce> forces, f0, fm, f1;
  std::vector<Sample> mid;
  // Stance: phase by phase so the steps end exactly on T1 and T2. Classic RK4 on common's
  // srbAccelerations with the planned per-foot GRFs evaluated at each stage's time (t, t + h/2, t + h).
  double t = 0;
  for (const int phase : {0, 1}) {
    const double d = phase == 0 ? p.d1 : p.d2;
    // The stance inertia about the plane normal the plan used in this phase (frontal: planted-feet effective).
    if (s.planar()) prm.inertia_B = Mat3(s.robot.body_inertia_B.asDiagonal()) +
                                    ((phase == 0 ? s.stance_inertia[0] : p.stance_inertia2) - s.inertia) * s.normal_W * s.normal_W.transpose();
    const int n = std::max(1, static_cast<int>(std::ceil(d / dt - 1e-9)));
    const double h = d / n;
    std::vector<double> times(2 * n + 1);
    for (int k = 0; k <= 2 * n; ++k) times[k] = std::min(t + 0.5 * k * h, t + d - 1e-12 * (k == 2 * n));
    rollout(s, p, times, &mid);
    auto forcesAt = [&](int k, std::vector<PointForce>* f) {
      f->clear();
      Vec3 F = Vec3::Zero();
      for (int leg = 0; leg < kNumLegs; ++leg)
        if (mid[k].contact[leg] || mid[k].force_W[leg].squaredNorm() > 0) {
          f->push_back({s.foot_W[leg], mid[k].force_W[leg]});
          F += mid[k].force_W[leg];
        }
      if (phase == 1 && p.p2_multibody) {
        // Multibody phase 2 (design_decoder.cpp): the trunk turns by I theta'' = M_c, the moment about the
        // whole-robot CoM B + o, i.e. the moment about B plus the couple -(o x F) about the normal, applied as
        // two opposite forces.
        const double tau = times[k] - p.T1;
        const double Fu = F.dot(s.axis_u_W), Fz = F.z();
        const double C = -s.kappa * (p.p2_oz(tau) * Fu - p.p2_ou(tau) * Fz);
        const Vec3 d = s.axis_u_W.cross(s.normal_W);  // d x axis_u = normal
        f->push_back({x.pos_W + 0.5 * d, C * s.axis_u_W});
        f->push_back({x.pos_W - 0.5 * d, -C * s.axis_u_W});
      }
    };
    for (int k = 0; k < n; ++k) {
      forcesAt(2 * k, &f0);
      forcesAt(2 * k + 1, &fm);
      forcesAt(2 * k + 2, &f1);
      x = srbStepRk4(prm, x, f0, fm, f1, h);
    }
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
  Vec3 o2, ov2;
  {
    std::array<Vec3, kNumLegs> q, qd;
    flightComposite(s, p, p.T2, &q, &qd, &I2, &h2, nullptr, &o2, &ov2);
  }
  const double L = I2 * rate_sim + h2;
  // The ballistic body is the whole-robot CoM: shift B by the lift-off posture's composite CoM, and back by
  // the landing posture's at touchdown.
  auto shift = [&](const Vec2& dp, const Vec2& dv) {
    x.pos_W += dp.x() * s.axis_u_W + Vec3(0, 0, dp.y());
    x.vel_W += dv.x() * s.axis_u_W + Vec3(0, 0, dv.y());
  };
  shift(s.toPlane(o2, 0.0, 0.0, theta), s.planeVelocity(o2, ov2, theta, rate_sim));
  const int n = std::max(1, static_cast<int>(std::ceil(p.d3 / dt - 1e-9)));
  const double h = p.d3 / n;
  forces.clear();
  for (int k = 0; k < n; ++k) {
    const double t0 = p.T2 + k * h;
    const double k1 = flightRate(s, p, L, t0), k2 = flightRate(s, p, L, t0 + 0.5 * h),
                 k4 = flightRate(s, p, L, t0 + h);
    theta += h * (k1 + 4 * k2 + k4) / 6.0;  // RK4 of a time-only right-hand side
    x = srbStepRk4(prm, x, forces, h);     // ballistic translation
  }
  shift(-s.toPlane(p.rest.com_landed, 0.0, 0.0, theta), Vec2::Zero());
  const Vec3 target = s.u3 * s.axis_u_W + Vec3(0, 0, s.z3);
  out.landing_position_error_m = (x.pos_W - (s.planar() ? target : Vec3(0, 0, s.z3))).norm();
  out.landing_orientation_error_rad = std::abs(theta - p.s3.theta) + tilt;  // the planned touchdown (yaw: aimed short)
  return out;
}

}  // namespace jump::planner
