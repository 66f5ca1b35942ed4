// From the design vector (paper Eq. 12, extended by a tuck depth) to phase-wise polynomial GRFs
// (paper Eq. 11, extended so forces are continuous: docs/formulation.md):
//  phase 1 [0, T1], four feet: net planar wrench, force quadratic and moment cubic in t, starting from the
//          standing force (continuity at t = 0), reaching s(T1), and ending with the lifting pair at zero
//          force (continuity at T1);
//  phase 2 [T1, T2], the pushing pair: force quartic in t, continuous at T1, zero at take-off T2, reaching
//          s(T2); the translational conditions leave one shape per axis whose amplitudes the two angular
//          conditions fix through a 2x2 linear system (the bilinear terms cancel, docs/formulation.md);
//  flight [T2, T3]: ballistic CoM; rotation by the composite-inertia model (flight_model.cpp); s(T2)
//          follows from s(T3) by a short fixed-point iteration (the lift-off posture depends on s(T2)).
#include <Eigen/Dense>
#include <algorithm>
#include <cmath>

#include "formulation/jump_model.h"

namespace jump::planner {
namespace {

// [int_0^1 s^k, int_0^1 (1 - s) s^k, s^k at 1] for k = 1, 2, 3.
const Eigen::Matrix3d& cubicConditionsInverse() {
  static const Eigen::Matrix3d inv = [] {
    Eigen::Matrix3d K;
    K << 1.0 / 2, 1.0 / 3, 1.0 / 4, 1.0 / 6, 1.0 / 12, 1.0 / 20, 1.0, 1.0, 1.0;
    return Eigen::Matrix3d(K.inverse());
  }();
  return inv;
}

// Phase 1 axis from rest: acc(s) = a1 s + a2 s^2 (s = t / d), reaching (x1, v1) from (x0, 0).
AxisMotion phase1Axis(double x0, double x1, double v1, double d) {
  const double A = v1 / d, B = (x1 - x0) / (d * d);
  const double cs[3] = {0.0, -6 * A + 24 * B, 12 * A - 36 * B};
  AxisMotion m;
  m.x0 = x0;
  m.v0 = 0;
  m.acc = fromScaled(cs, 3, d);
  m.finalize();
  return m;
}

// Phase 1 rotation from rest: acc(s) = b1 s + b2 s^2 + b3 s^3 with acc(1) = acc_end.
AxisMotion phase1Rotation(double th1, double w1, double acc_end, double d) {
  const Eigen::Vector3d rhs(w1 / d, th1 / (d * d), acc_end);
  const Eigen::Vector3d b = cubicConditionsInverse() * rhs;
  const double cs[4] = {0.0, b[0], b[1], b[2]};
  AxisMotion m;
  m.acc = fromScaled(cs, 4, d);
  m.finalize();
  return m;
}

// Phase 1 rotation without an end condition (yaw spin): acc(s) = a1 s + a2 s^2.
AxisMotion phase1Free(double th1, double w1, double d) { return phase1Axis(0.0, th1, w1, d); }

// Phase 2 "force per mass" f(s) = p0 + p1 s + p2 s^2 + p3 s^3 with f(0) = f0, f(1) = 0, and the impulse
// conditions of (x0, v0) -> (x1, v1) under a constant extra acceleration -g_axis.
Poly phase2Force(double f0, double x0, double v0, double x1, double v1, double g_axis, double d) {
  const double A = (v1 - v0 + g_axis * d) / d;
  const double B = (x1 - x0 - v0 * d + 0.5 * g_axis * d * d) / (d * d);
  const Eigen::Vector3d rhs(A - f0, B - 0.5 * f0, -f0);
  const Eigen::Vector3d p = cubicConditionsInverse() * rhs;
  const double cs[4] = {f0, p[0], p[1], p[2]};
  return fromScaled(cs, 4, d);
}

// The phase-2 null shape: phi(s) = s (1 - s)(s^2 - s + 1/5): zero at both ends, zero impulse and zero
// first moment, so adding it changes no translational boundary condition.
Poly phase2Shape(double d) {
  const double cs[5] = {0.0, 0.2, -1.2, 2.0, -1.0};
  return fromScaled(cs, 5, d);
}

// Unit-peak shapes that change no boundary condition (docs/formulation.md, "shape parameters"):
//  phase 1: psi(s) = s - 4 s^2 + 10/3 s^3 (zero at s = 0, zero impulse and first moment over the phase);
//  phase 2: phi2(s) = s (1 - s)(s - 1/2)(s^2 - s + 1/7) (zero at both ends, zero impulse and first moment).
double shapePeak(const double* cs, int n) {
  double peak = 0;
  for (int i = 0; i <= 200; ++i) {
    const double u = i / 200.0;
    double v = 0;
    for (int k = n - 1; k >= 0; --k) v = v * u + cs[k];
    peak = std::max(peak, std::abs(v));
  }
  return peak;
}
Poly normalisedShape(const double* cs, int n, double peak, double d) {
  static_assert(Poly::kCapacity >= 6, "shape degree");
  double scaled[8];
  for (int k = 0; k < n; ++k) scaled[k] = cs[k] / peak;
  return fromScaled(scaled, n, d);
}
Poly phase1Shape(double d) {
  static const double cs[4] = {0.0, 1.0, -4.0, 10.0 / 3.0};
  static const double peak = shapePeak(cs, 4);  // once: the shape does not depend on d
  return normalisedShape(cs, 4, peak, d);
}
Poly phase2SecondShape(double d) {
  // s (1 - s)(s - 1/2)(s^2 - s + 1/7) expanded.
  static const double cs[6] = {0.0, -1.0 / 14, 5.0 / 7, -15.0 / 7, 2.5, -1.0};
  static const double peak = shapePeak(cs, 6);
  return normalisedShape(cs, 6, peak, d);
}

AxisMotion motion(double x0, double v0, const Poly& acc) {
  AxisMotion m;
  m.x0 = x0;
  m.v0 = v0;
  m.acc = acc;
  m.finalize();
  return m;
}

bool finite(const PlanarState& s) {
  return std::isfinite(s.u) && std::isfinite(s.z) && std::isfinite(s.theta) && std::isfinite(s.du) &&
         std::isfinite(s.dz) && std::isfinite(s.dtheta);
}

// In-plane (u, z) of a world point.
Vec2 planeOf(const TaskSetup& setup, const Vec3& p_W) { return Vec2(p_W.dot(setup.axis_u_W), p_W.z()); }

// How one pair folds in flight: tuck depth, full-tuck posture and untuck lead (the config's, or the
// obstacle-swing design entries).
struct PairSwing {
  double depth = 0;
  Vec3 q_tuck_full = Vec3::Zero();
  double lead = 0;
  bool hip_as_given = false;   // jump over obstacles: the tuck hip is q_tuck_full's, the depth folds the knee
  bool ramp_whole_lead = false;  // jump over obstacles: the untuck ramps over the whole lead
};

PairSwing pairSwing(const TaskSetup& setup, const double* x, int leg, double depth) {
  const PlannerConfig& c = *setup.config;
  PairSwing p;
  p.depth = depth;
  p.q_tuck_full = setup.q_tuck[leg];
  p.lead = c.untuck_lead;
  const DesignLayout& ix = setup.layout;
  if (setup.obstacle_swing) {
    const bool front = frontSign(leg) > 0;
    if (!front) p.depth = x[ix.tuck_rear];
    p.q_tuck_full[1] = front ? x[ix.hip_tuck_front] : x[ix.hip_tuck_rear];
    p.lead = front ? x[ix.lead_front] : x[ix.lead_rear];
    p.hip_as_given = p.ramp_whole_lead = setup.over_obstacle;
  }
  return p;
}

Swing makeSwing(const TaskSetup& setup, double t0, const Vec3& q0, const Vec3& qd0, int leg, const PairSwing& ps,
                double T3) {
  const PlannerConfig& c = *setup.config;
  Swing s;
  s.t0 = t0;
  s.q0 = q0;
  s.qd0 = qd0;
  s.q_land = setup.q_land[leg];
  s.q_tuck = s.q_land + ps.depth * (ps.q_tuck_full - s.q_land);
  double ramp = c.tuck_ramp, lead = ps.lead, uramp = std::min(c.untuck_ramp, ps.lead), knee_ramp = 0;
  if (ps.hip_as_given) {
    // Jump over obstacles: the tuck hip as given; the tuck ramp is long enough for the joint speed limits
    // (a cubic Hermite from rest peaks at 1.5 |dq| / ramp; 1.6 leaves room for the lift-off speed), and the
    // untuck ramps over its whole lead.
    s.q_tuck[1] = ps.q_tuck_full[1];
    auto need = [&](int j) { return 1.6 * std::abs(s.q_tuck[j] - q0[j]) / (c.speed_fraction * setup.robot.qd_max[j]); };
    knee_ramp = std::max(ramp, need(2));
    // Knee first: the hip swings over a longer ramp, so a lifted foot rises before it travels (a rear foot
    // swinging forward under the trunk, a front foot lifting off before an obstacle's near face).
    ramp = std::max(need(1), c.over_tuck_hip_ramp_factor * knee_ramp);
  }
  if (ps.ramp_whole_lead) uramp = ps.lead;
  const double avail = T3 - t0;
  if (ramp + lead > avail) {
    const double k = avail / (ramp + lead);
    ramp *= k;
    lead *= k;
    uramp *= k;
    knee_ramp *= k;
  }
  s.t_tucked = t0 + ramp;
  if (knee_ramp > 0 && knee_ramp < ramp) s.t_knee_tucked = t0 + knee_ramp;
  s.t_untuck = T3 - lead;
  s.t_landed = s.t_untuck + uramp;
  return s;
}

// Simpson's rule for the rotation over [a, b] with n intervals; *rate_a (if given) receives the rate at a, and
// *com_a, *com_vel_a (if given) the composite CoM from B and its rate there.
double simpson(const TaskSetup& setup, const DecodedPlan& plan, double L, double a, double b, int n,
               SwingTermsMemo* memo, double* rate_a = nullptr, Vec3* com_a = nullptr, Vec3* com_vel_a = nullptr) {
  const double fa = flightRate(setup, plan, L, a, memo, com_a, com_vel_a);
  if (rate_a) *rate_a = fa;
  if (b <= a) return 0.0;
  const double h = (b - a) / n;
  double sum = fa + flightRate(setup, plan, L, b, memo);
  for (int i = 1; i < n; ++i) sum += (i % 2 ? 4.0 : 2.0) * flightRate(setup, plan, L, a + i * h, memo);
  return sum * h / 3.0;
}

}  // namespace

void decodeDesign(const TaskSetup& setup, const double* x, DecodedPlan* plan, int flight_intervals) {
  DecodedPlan& P = *plan;
  P = DecodedPlan();
  const double m = setup.mass, Is1 = setup.stance_inertia[0], Is2 = setup.stance_inertia[1], g = setup.gravity,
               sg = setup.sigma;
  P.stance_inertia2 = Is2;
  const bool planar = setup.planar();
  const DesignLayout& ix = setup.layout;
  P.d1 = x[ix.d1];
  P.d2 = x[ix.d2];
  P.d3 = x[ix.d3];
  P.T1 = P.d1;
  P.T2 = P.d1 + P.d2;
  P.T3 = P.T2 + P.d3;
  if (planar) {
    P.s1 = PlanarState{sg * x[ix.u1], setup.stand_z + x[ix.z1], sg * x[ix.th1], sg * x[ix.du1], x[ix.dz1], sg * x[ix.dth1]};
    P.s3 = PlanarState{setup.u3, setup.z3, setup.theta3, sg * x[ix.du3], x[ix.dz3], sg * x[ix.dth3]};
    P.tuck_depth = x[ix.tuck];
  } else {
    P.s1 = PlanarState{0.0, setup.stand_z + x[ix.z1], sg * x[ix.th1], 0.0, x[ix.dz1], sg * x[ix.dth1]};
    // The yaw spin touches down short of the target by the yaw it turns on after touchdown (measured, by rate).
    const double rate3 = sg * x[ix.dth3];
    P.s3 = PlanarState{0.0, setup.z3, setup.theta3 - spinOvershoot(*setup.config, rate3), 0.0, x[ix.dz3], rate3};
    P.tuck_depth = x[ix.tuck];
  }
  const PlanarState& s1 = P.s1;

  // Phase 1: translation from rest at the stand.
  P.p1u = phase1Axis(0.0, s1.u, s1.du, P.d1);
  P.p1z = phase1Axis(setup.stand_z, s1.z, s1.dz, P.d1);
  double b2u = 0, b2z = 0;
  if (planar && ix.hasShapes()) {
    const Poly psi = phase1Shape(P.d1);
    P.p1u = motion(P.p1u.x0, 0.0, P.p1u.acc + sg * x[ix.a1u] * psi);
    P.p1z = motion(P.p1z.x0, 0.0, P.p1z.acc + x[ix.a1z] * psi);
    b2u = sg * x[ix.a2u];
    b2z = x[ix.a2z];
  }
  const double Fu1 = m * P.p1u.accel(P.d1), Fz1 = m * (P.p1z.accel(P.d1) + g);
  if (planar) {
    // The lifting pair reaches zero force at T1: the whole wrench passes through the pushing foot.
    const Vec2 p = planeOf(setup, setup.foot_W[setup.push_leg]);
    const Vec2 r = p - Vec2(s1.u, s1.z);
    const double M_end = setup.kappa * (r.y() * Fu1 - r.x() * Fz1);
    P.p1th = phase1Rotation(s1.theta, s1.dtheta, M_end / Is1, P.d1);
    if (ix.hasMomentShape()) {
      // Moment shape: zero at both ends, zero angular impulse and first moment (the phase-2 null shape).
      const Poly phi = phase2Shape(P.d1);
      P.p1th = motion(0.0, 0.0, P.p1th.acc + (sg * x[ix.a1th] / 0.0125) * phi);  // 0.0125: peak of phi
    }
  } else {
    P.p1th = phase1Free(s1.theta, s1.dtheta, P.d1);
  }

  // Legs that lift at T1 (planar: the other pair) start their swing there.
  std::array<Swing, kNumLegs>& sw = P.swing;
  if (planar) {
    Vec3 q, qd;
    LegPoints pts;
    double excess;
    stanceLeg(setup, s1, setup.lift_leg, &q, &qd, &pts, &excess);
    sw[setup.lift_leg] = makeSwing(setup, P.T1, q, qd, setup.lift_leg, pairSwing(setup, x, setup.lift_leg, P.tuck_depth), P.T3);
    P.swing_valid[setup.lift_leg] = true;
  }

  // Flight: the whole-robot CoM is ballistic, backwards from touchdown. At T3 the legs rest in the landing
  // posture, whose composite CoM sits at o3 from B: c3 = B3 + R(theta3) o3, c3' = B3' + theta3' x R o3.
  const PlanarState& s3 = P.s3;
  computeLandedRest(setup, &P);
  const Vec2 c3 = Vec2(s3.u, s3.z) + setup.toPlane(P.rest.com_landed, 0.0, 0.0, s3.theta);
  const Vec2 cv3 = Vec2(s3.du, s3.dz) + setup.planeVelocity(P.rest.com_landed, Vec3::Zero(), s3.theta, s3.dtheta);
  P.com_vel2 = Vec2(cv3.x(), cv3.y() + g * P.d3);
  P.com2 = Vec2(c3.x() - cv3.x() * P.d3, c3.y() - cv3.y() * P.d3 - 0.5 * g * P.d3 * P.d3);
  // B at take-off is the CoM less the lift-off posture's offset (solved with the rotation below); the first
  // guess takes the landing posture's.
  PlanarState s2;
  s2.u = P.com2.x() - (c3.x() - s3.u);
  s2.z = P.com2.y() - (c3.y() - s3.z);
  s2.du = P.com_vel2.x() - (cv3.x() - s3.du);
  s2.dz = P.com_vel2.y() - (cv3.y() - s3.dz);
  // Angular momentum in flight from the landing posture (legs at rest relative to the trunk at T3).
  P.flight_L = P.rest.I_landed * s3.dtheta;
  const double L = P.flight_L;
  const int n_push = planar ? 1 : 4;
  const int push_legs[4] = {planar ? setup.push_leg : 0, 1, 2, 3};
  std::array<PairSwing, 4> push_swing{};
  for (int i = 0; i < n_push; ++i) push_swing[i] = pairSwing(setup, x, push_legs[i], P.tuck_depth);
  // Initial guess, then the fixed point (lift-off posture <-> state at T2).
  s2.theta = s3.theta - s3.dtheta * P.d3;
  s2.dtheta = s3.dtheta;
  double tail = 0.0, change = 1.0;
  bool tail_done = false;
  // The lifting pair's swing stays as it is through the iteration: its terms at the head's nodes are kept.
  SwingTermsMemo lift_memo;
  lift_memo.leg = planar ? setup.lift_leg : -1;
  const double tol = flight_intervals > 0 ? 1e-10 : 1e-7;
  for (int it = 0; it < 40 && change > tol; ++it) {
    for (int i = 0; i < n_push; ++i) {
      const int leg = push_legs[i];
      Vec3 q, qd;
      LegPoints pts;
      double excess;
      stanceLeg(setup, s2, leg, &q, &qd, &pts, &excess);
      sw[leg] = makeSwing(setup, P.T2, q, qd, leg, push_swing[i], P.T3);
      P.swing_valid[leg] = true;
    }
    // The part of the flight after the pushing legs' tuck ramp does not depend on the iteration.
    const double t_a = sw[push_legs[0]].t_tucked;
    if (!tail_done) {
      computeTuckedRest(setup, &P);  // every counted leg's swing is made now
      tail = simpson(setup, P, L, t_a, P.T3, flight_intervals > 0 ? flight_intervals : setup.config->flight_rotation_intervals,
                     nullptr);
      tail_done = true;
    }
    // The rate at T2 and the lift-off posture's composite CoM o2 (from B) and its rate come with the head.
    double rate2;
    Vec3 o2, ov2;
    const int n_head = flight_intervals > 0 ? 16 : 4;
    // A knee-first tuck has a kink where the knee stops: integrate both sides of it separately.
    const double t_k = sw[push_legs[0]].t_knee_tucked;
    const double head = t_k > P.T2 && t_k < t_a
                            ? simpson(setup, P, L, P.T2, t_k, n_head, &lift_memo, &rate2, &o2, &ov2) +
                                  simpson(setup, P, L, t_k, t_a, n_head, &lift_memo)
                            : simpson(setup, P, L, P.T2, t_a, n_head, &lift_memo, &rate2, &o2, &ov2);
    const double theta2 = s3.theta - head - tail;
    // B = CoM - R o2 and B' = CoM' - theta2' x R o2 - R o2'.
    const double c2 = std::cos(theta2), sn2 = std::sin(theta2);
    const Vec2 b2 = P.com2 - setup.toPlane(o2, 0.0, 0.0, c2, sn2);
    const Vec2 bv2 = P.com_vel2 - setup.planeVelocity(o2, ov2, c2, sn2, rate2);
    change = std::abs(theta2 - s2.theta) + std::abs(rate2 - s2.dtheta) * 0.01 + std::abs(b2.x() - s2.u) +
             std::abs(b2.y() - s2.z) + 0.01 * (std::abs(bv2.x() - s2.du) + std::abs(bv2.y() - s2.dz));
    s2.theta = theta2;
    s2.dtheta = rate2;
    s2.u = b2.x();
    s2.z = b2.y();
    s2.du = bv2.x();
    s2.dz = bv2.y();
  }
  P.s2 = s2;
  // An unconverged fixed point shows up as a landing-orientation error of about `change` rad: only one that
  // matters (> 1e-5 rad) is a validity violation.
  P.residual = change > 1e-5 ? change : 0.0;
  // Planar copies of the representative legs' swings to their partners are made by the rollout.

  // Phase 2.
  const double f0u = Fu1 / m, f0z = Fz1 / m;
  Poly fu = phase2Force(f0u, s1.u, s1.du, s2.u, s2.du, 0.0, P.d2);
  Poly fz = phase2Force(f0z, s1.z, s1.dz, s2.z, s2.dz, g, P.d2);
  if (b2u != 0 || b2z != 0) {
    const Poly phi2 = phase2SecondShape(P.d2);
    fu = fu + b2u * phi2;
    fz = fz + b2z * phi2;
  }
  const Poly minus_g = Poly::constant(-g);
  if (planar) {
    const Poly phi = phase2Shape(P.d2);
    // CoM for the particular forces and the shape's displacement.
    Poly cu = integrate(integrate(fu)), cz = integrate(integrate(fz + minus_g));
    cu.c[0] += s1.u;
    cu.c[1] += s1.du;
    cz.c[0] += s1.z;
    cz.c[1] += s1.dz;
    const Poly Phi = integrate(integrate(phi));
    const Vec2 p = planeOf(setup, setup.foot_W[setup.push_leg]);
    // Effective stance inertia (frontal): the phase-2 inertia is calibrated so that the GRFs' angular impulse
    // over both stance phases equals the flight's angular momentum, i.e. the momentum of the planned joint motion
    // at take-off (docs/formulation.md, "stance rotation"); blended to the planted-feet value when the phase adds
    // little rotation (jumps), and kept within [0.7, 1.4] times it.
    if (setup.calibrate_stance_rotation) {
      const double dw = P.s2.dtheta - s1.dtheta;
      const double w = std::min(1.0, std::abs(dw) / 2.0);
      if (w > 0) {
        const double exact = (P.flight_L - Is1 * s1.dtheta) / dw;
        const double calibrated = std::min(1.4 * Is2, std::max(0.7 * Is2, std::isfinite(exact) ? exact : Is2));
        P.stance_inertia2 = w * calibrated + (1.0 - w) * Is2;
      }
    }
    // The two angular conditions fix the shape amplitudes (alpha). Rotation law: I theta'' = M with M the GRF
    // moment about the point B + o(tau) (o = 0: the rigid body about B).
    Eigen::Vector2d alpha(0, 0);
    auto solveRotation = [&](double I, const Poly& ou, const Poly& oz) {
      const Poly ru = Poly::constant(p.x()) - cu - ou, rz = Poly::constant(p.y()) - cz - oz;
      const double k = setup.kappa * m / I;
      const Poly G0 = k * (rz * fu - ru * fz);
      const Poly Gu = k * (rz * phi + Phi * fz);
      const Poly Gz = k * (-1.0 * (Phi * fu) - ru * phi);
      // int_0^d G and int_0^d (d - tau) G = (double integral)(d).
      auto I1 = [&](const Poly& G) { return integrate(G)(P.d2); };
      auto I2 = [&](const Poly& G) { return integrate(integrate(G))(P.d2); };
      Eigen::Matrix2d A;
      A << I1(Gu), I1(Gz), I2(Gu), I2(Gz);
      const Eigen::Vector2d b(s2.dtheta - s1.dtheta - I1(G0), s2.theta - s1.theta - s1.dtheta * P.d2 - I2(G0));
      const double det = A.determinant();
      const double scale = A.cwiseAbs().maxCoeff();
      const bool ok = std::abs(det) > 1e-14 * scale * scale && std::isfinite(det);
      alpha = ok ? Eigen::Vector2d(A.inverse() * b) : Eigen::Vector2d(0, 0);
      P.p2u = motion(s1.u, s1.du, fu + alpha[0] * phi);
      P.p2z = motion(s1.z, s1.dz, fz + alpha[1] * phi + minus_g);
      P.p2th = motion(s1.theta, s1.dtheta, G0 + alpha[0] * Gu + alpha[1] * Gz);
      return ok;
    };
    bool solved = solveRotation(P.stance_inertia2, Poly(), Poly());
    // Multibody phase 2 (sagittal flips): with one pair planted the trunk pivots freely about its feet, and the
    // multibody robot tracking the planned joints turns by dL/dt = M_c, L = I(q) theta' + h(q, qd) its angular
    // momentum about the whole-robot CoM c = B + o, M_c the GRFs' moment about c. Along the motion just solved,
    // at nodes over the phase: the effective inertia I_e = I(q) + h_w (h_w: the planted legs' counter-rotation
    // momentum per unit trunk rate; 0.20-0.23 against Table I's 0.26 on back flips) and the offset o; the phase is
    // solved again with their mean I_e and the GRF moment about B + o(tau) (o fitted by a cubic), twice
    // (docs/formulation.md, "stance rotation"). Not modelled: the momentum of the joint motion at theta' = 0
    // (legs stretching, the lifting pair's swing): as a known moment it made this iteration diverge.
    if (setup.multibody_stance2 && solved) {
      constexpr int kNodes = 9;
      constexpr double kPi = 3.14159265358979323846;
      constexpr int kPasses = 2;
      for (int pass = 0; pass < kPasses && solved; ++pass) {
        double sj[kNodes], Iej[kNodes], ouj[kNodes], ozj[kNodes];
        double lw = 0, ww = 0;
        for (int j = 0; j < kNodes; ++j) {
          const double sn = 0.5 * (1.0 - std::cos(kPi * j / (kNodes - 1)));
          const double tau = sn * P.d2;
          const PlanarState b{P.p2u.pos(tau), P.p2z.pos(tau), P.p2th.pos(tau),
                              P.p2u.vel(tau), P.p2z.vel(tau), P.p2th.vel(tau)};
          // h_w: the planted legs' joint speeds per unit trunk rate (body translation held still).
          std::array<Vec3, kNumLegs> q{}, qd{}, qdw{};  // qd: swing speeds (unused here)
          LegPoints pts;
          double excess;
          PlanarState turning = b;
          turning.du = turning.dz = 0;
          turning.dtheta = 1.0;
          stanceLeg(setup, turning, setup.push_leg, &q[setup.push_leg], &qdw[setup.push_leg], &pts, &excess);
          const int lift = setup.lift_leg;
          const SwingSegment seg = sw[lift].eval(P.T1 + tau, &q[lift], &qd[lift]);
          // A lifting leg resting in its tuck (at zero speed here, as qdw) has the cached points and terms.
          std::array<const LegPoints*, kNumLegs> known{};
          std::array<const LegInertiaTerms*, kNumLegs> known_terms{};
          if (seg == SwingSegment::kTucked && P.rest.has_tucked && q[lift] == P.rest.q_tucked[lift]) {
            known[lift] = &P.rest.tucked[lift];
            known_terms[lift] = &P.rest.tucked_terms[lift];
          }
          double Ic, hw;
          Vec3 com_B;
          compositeAboutNormal(setup, q, qdw, &Ic, &hw, nullptr, &known, &com_B, nullptr, &known_terms);
          const Vec2 o = setup.toPlane(com_B, 0.0, 0.0, b.theta);
          sj[j] = sn;
          Iej[j] = Ic + hw;
          ouj[j] = o.x();
          ozj[j] = o.y();
          const double wt = (j == 0 || j == kNodes - 1) ? 0.5 : 1.0;
          lw += wt * Iej[j];
          ww += wt;
        }
        const double Ie = std::min(1.5 * Is2, std::max(0.5 * Is2, lw / ww));
        {
          // o(s) cubic, least squares.
          Eigen::Matrix<double, kNodes, 4> Ao;
          Eigen::Matrix<double, kNodes, 1> bu, bz;
          for (int j = 0; j < kNodes; ++j) {
            const double sn = sj[j];
            Ao.row(j) << 1.0, sn, sn * sn, sn * sn * sn;
            bu[j] = ouj[j];
            bz[j] = ozj[j];
          }
          const auto qr = Ao.colPivHouseholderQr();
          const Eigen::Vector4d cu4 = qr.solve(bu), cz4 = qr.solve(bz);
          const double us[4] = {cu4[0], cu4[1], cu4[2], cu4[3]}, zs[4] = {cz4[0], cz4[1], cz4[2], cz4[3]};
          P.p2_ou = fromScaled(us, 4, P.d2);
          P.p2_oz = fromScaled(zs, 4, P.d2);
        }
        P.stance_inertia2 = Ie;
        P.p2_multibody = true;
        solved = solveRotation(Ie, P.p2_ou, P.p2_oz);
      }
    }
    if (!solved) P.residual += 1.0;
  } else {
    P.p2u = motion(0.0, 0.0, Poly());
    P.p2z = motion(s1.z, s1.dz, fz + minus_g);
    const double a0 = P.p1th.accel(P.d1);
    P.p2th = motion(s1.theta, s1.dtheta, phase2Force(a0, s1.theta, s1.dtheta, s2.theta, s2.dtheta, 0.0, P.d2));
  }
  // Boundary check: phase 2 must end in s(T2).
  const double d2 = P.d2;
  P.residual += std::abs(P.p2u.pos(d2) - s2.u) + std::abs(P.p2z.pos(d2) - s2.z) +
                std::abs(P.p2th.pos(d2) - s2.theta) +
                0.01 * (std::abs(P.p2u.vel(d2) - s2.du) + std::abs(P.p2z.vel(d2) - s2.dz) +
                        std::abs(P.p2th.vel(d2) - s2.dtheta));
  P.ok = finite(s2) && std::isfinite(P.residual);
  if (!P.ok) P.residual = 1e3;
}

}  // namespace jump::planner
