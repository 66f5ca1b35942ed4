// Validation of a plan (paper III-B invariant, docs/formulation.md): integrate the rigid-body equations
// forward from the stand with the planned GRFs and compare with the planned touchdown pose.
#include <cmath>

#include "jump/srb_dynamics.h"
#include "formulation/plan_outputs.h"

namespace jump::planner {
namespace {

// Steps per phase round d / dt up, less this so that a whole number of steps is not one more.
constexpr double kStepRounding = 1e-9;
// s: the last stage time of a phase is held this far inside it, so that it samples the phase's own forces; the
// same tolerance tells which phase's planned end state the simulation has reached.
constexpr double kPhaseEndInset = 1e-12;
// Below this norm the orientation error's rotation vector is zero.
constexpr double kZeroRotation = 1e-15;

int stepsFor(double d, double dt) { return std::max(1, static_cast<int>(std::ceil(d / dt - kStepRounding))); }

// The stance inertia about the plane normal the plan used in a phase (frontal: planted-feet effective).
void setStanceInertia(const TaskSetup& s, const DecodedPlan& p, int phase, SrbParams* prm) {
  if (!s.planar()) return;
  const double extra = (phase == 0 ? s.stance_inertia[0] : p.stance_inertia2) - s.inertia;
  prm->inertia_B = Mat3(s.robot.body_inertia_B.asDiagonal()) + extra * s.normal_W * s.normal_W.transpose();
}

// The planned per-foot GRFs of one rollout sample as point forces; in a multibody phase 2 with the couple
// that moves their moment from B to the whole-robot CoM.
void forcesAt(const TaskSetup& s, const DecodedPlan& p, const Sample& mid, double t, int phase, const Vec3& pos_W,
              std::vector<PointForce>* f) {
  f->clear();
  Vec3 F = Vec3::Zero();
  for (int leg = 0; leg < kNumLegs; ++leg)
    if (mid.contact[leg] || mid.force_W[leg].squaredNorm() > 0) {
      f->push_back({s.foot_W[leg], mid.force_W[leg]});
      F += mid.force_W[leg];
    }
  if (phase == 1 && p.p2_multibody) {
    // Multibody phase 2 (phase2_solve.cpp): the trunk turns by I theta'' = M_c, the moment about the
    // whole-robot CoM B + o, i.e. the moment about B plus the couple -(o x F) about the normal, applied as
    // two opposite forces.
    const double tau = t - p.T1;
    const double Fu = F.dot(s.axis_u_W), Fz = F.z();
    const double C = -s.kappa * (p.p2_oz(tau) * Fu - p.p2_ou(tau) * Fz);
    const Vec3 d = s.axis_u_W.cross(s.normal_W);  // d x axis_u = normal
    f->push_back({pos_W + 0.5 * d, C * s.axis_u_W});
    f->push_back({pos_W - 0.5 * d, -C * s.axis_u_W});
  }
}

// Stance: phase by phase so the steps end exactly on T1 and T2. Classic RK4 on common's srbAccelerations with
// the planned per-foot GRFs evaluated at each stage's time (t, t + h/2, t + h).
void resimulateStance(const TaskSetup& s, const DecodedPlan& p, SrbParams* prm, RigidBodyState* state,
                      Resimulation* out) {
  RigidBodyState& x = *state;
  const double dt = s.config->final_dt;
  std::vector<PointForce> f0, fm, f1;
  std::vector<Sample> mid;
  double t = 0;
  for (const int phase : {0, 1}) {
    const double d = phase == 0 ? p.d1 : p.d2;
    setStanceInertia(s, p, phase, prm);
    const int n = stepsFor(d, dt);
    const double h = d / n;
    std::vector<double> times(2 * n + 1);
    for (int k = 0; k <= 2 * n; ++k) times[k] = std::min(t + 0.5 * k * h, t + d - kPhaseEndInset * (k == 2 * n));
    rollout(s, p, times, &mid);
    for (int k = 0; k < n; ++k) {
      forcesAt(s, p, mid[2 * k], times[2 * k], phase, x.pos_W, &f0);
      forcesAt(s, p, mid[2 * k + 1], times[2 * k + 1], phase, x.pos_W, &fm);
      forcesAt(s, p, mid[2 * k + 2], times[2 * k + 2], phase, x.pos_W, &f1);
      x = srbStepRk4(*prm, x, f0, fm, f1, h);
    }
    t += d;
    const PlanarState& planned = t < p.T2 - kPhaseEndInset ? p.s1 : p.s2;
    out->max_position_error_m = std::max(out->max_position_error_m, (x.pos_W - bodyPosition(s, planned)).norm());
  }
}

// Rotation about the family's axis at take-off (*about, unwrapped next to the plan's by the caller) and the tilt
// off the axis, from the rotation vector (log map) of the planned-vs-simulated take-off orientation.
void takeOffRotationError(const TaskSetup& s, const DecodedPlan& p, const RigidBodyState& x, double* about,
                          double* tilt) {
  const Eigen::Quaterniond qrel(Eigen::AngleAxisd(p.s2.theta, s.normal_W).toRotationMatrix().transpose() * x.R_WB);
  const double vn = qrel.vec().norm();
  const Vec3 axis_part = vn < kZeroRotation ? Vec3(Vec3::Zero())
                                            : Vec3(qrel.vec() * (2.0 * std::atan2(vn, qrel.w()) / vn));
  *about = axis_part.dot(s.normal_W);
  *tilt = (axis_part - *about * s.normal_W).norm();
}

// Flight: L from the re-simulated take-off rate in the lift-off posture, then (L - h) / I by RK4; the ballistic
// body is the whole-robot CoM: B shifted by the lift-off posture's composite CoM, and back by the landing
// posture's at touchdown. Advances *theta and *state to touchdown.
void resimulateFlight(const TaskSetup& s, const DecodedPlan& p, const SrbParams& prm, double* theta_io,
                      RigidBodyState* state) {
  RigidBodyState& x = *state;
  double& theta = *theta_io;
  const double rate_sim = x.omega_W.dot(s.normal_W);
  double I2, h2;
  Vec3 o2, ov2;
  {
    std::array<Vec3, kNumLegs> q, qd;
    flightComposite(s, p, p.T2, &q, &qd, &I2, &h2, nullptr, &o2, &ov2);
  }
  const double L = I2 * rate_sim + h2;
  auto shift = [&](const Vec2& dp, const Vec2& dv) {
    x.pos_W += dp.x() * s.axis_u_W + Vec3(0, 0, dp.y());
    x.vel_W += dv.x() * s.axis_u_W + Vec3(0, 0, dv.y());
  };
  shift(s.toPlane(o2, 0.0, 0.0, theta), s.planeVelocity(o2, ov2, theta, rate_sim));
  const int n = stepsFor(p.d3, s.config->final_dt);
  const double h = p.d3 / n;
  const std::vector<PointForce> forces;
  for (int k = 0; k < n; ++k) {
    const double t0 = p.T2 + k * h;
    const double k1 = flightRate(s, p, L, t0), k2 = flightRate(s, p, L, t0 + 0.5 * h),
                 k4 = flightRate(s, p, L, t0 + h);
    theta += h * (k1 + 4 * k2 + k4) / 6.0;  // RK4 of a time-only right-hand side
    x = srbStepRk4(prm, x, forces, h);     // ballistic translation
  }
  shift(-s.toPlane(p.rest.com_landed, 0.0, 0.0, theta), Vec2::Zero());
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
  resimulateStance(s, p, &prm, &x, &out);
  double about, tilt;
  takeOffRotationError(s, p, x, &about, &tilt);
  double theta = p.s2.theta + about;
  resimulateFlight(s, p, prm, &theta, &x);
  const Vec3 target = s.u3 * s.axis_u_W + Vec3(0, 0, s.z3);
  out.landing_position_error_m = (x.pos_W - (s.planar() ? target : Vec3(0, 0, s.z3))).norm();
  out.landing_orientation_error_rad = std::abs(theta - p.s3.theta) + tilt;  // the planned touchdown (yaw: aimed short)
  return out;
}

}  // namespace jump::planner
