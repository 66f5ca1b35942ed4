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
// The stages run in that order of dependence: boundary states, phase 1, the lifting pair's swing, the flight
// fixed point (which gives s(T2)), phase 2 (grf_polynomials.cpp, flight_swing.cpp, phase2_solve.cpp).
#include <array>
#include <cmath>

#include "formulation/decoder_stages.h"
#include "formulation/jump_model.h"

namespace jump::planner {
namespace {

using namespace decoder;  // the stages' helpers, within this file's stages

// Flight fixed point: iterations at most, and the change at which it stops on the final grid
// (flight_intervals given) and on the optimisation grid.
constexpr int kFixedPointIterations = 40;
constexpr double kFixedPointTolFinal = 1e-10, kFixedPointTolCoarse = 1e-7;
// Simpson intervals of the flight's head (take-off to the end of the pushing legs' tuck ramp), same grids.
constexpr int kHeadIntervalsFinal = 16, kHeadIntervalsCoarse = 4;
// An unconverged fixed point shows up as a landing-orientation error of about its change (rad): only one above
// this is a validity violation.
constexpr double kUnconvergedChange = 1e-5;
// Residual of a design that could not be decoded.
constexpr double kUndecodableResidual = 1e3;

bool finite(const PlanarState& s) {
  return std::isfinite(s.u) && std::isfinite(s.z) && std::isfinite(s.theta) && std::isfinite(s.du) &&
         std::isfinite(s.dz) && std::isfinite(s.dtheta);
}

// Phase times, s(T1) and s(T3) from the design, in physical signs.
void boundaryStates(const TaskSetup& setup, const double* x, DecodedPlan* plan) {
  DecodedPlan& P = *plan;
  const DesignLayout& ix = setup.layout;
  const double sg = setup.sigma;
  P.d1 = x[ix.d1];
  P.d2 = x[ix.d2];
  P.d3 = x[ix.d3];
  P.T1 = P.d1;
  P.T2 = P.d1 + P.d2;
  P.T3 = P.T2 + P.d3;
  if (setup.planar()) {
    P.s1 = PlanarState{sg * x[ix.u1],  setup.stand_z + x[ix.z1], sg * x[ix.th1],
                       sg * x[ix.du1], x[ix.dz1],                sg * x[ix.dth1]};
    P.s3 = PlanarState{setup.u3, setup.z3, setup.theta3, sg * x[ix.du3], x[ix.dz3], sg * x[ix.dth3]};
    P.tuck_depth = x[ix.tuck];
  } else {
    P.s1 = PlanarState{0.0, setup.stand_z + x[ix.z1], sg * x[ix.th1], 0.0, x[ix.dz1], sg * x[ix.dth1]};
    // The yaw spin touches down short of the target by the yaw it turns on after touchdown (measured, by rate).
    const double rate3 = sg * x[ix.dth3];
    P.s3 = PlanarState{0.0, setup.z3, setup.theta3 - spinOvershoot(*setup.config, rate3), 0.0, x[ix.dz3], rate3};
    P.tuck_depth = x[ix.tuck];
  }
}

// Phase 1 [0, T1]: translation from rest at the stand plus the force shapes; the rotation ends with the whole
// wrench through the pushing foot (planar) or free (yaw).
Phase1End phase1(const TaskSetup& setup, const double* x, DecodedPlan* plan) {
  DecodedPlan& P = *plan;
  const DesignLayout& ix = setup.layout;
  const double m = setup.mass, Is1 = setup.stance_inertia[0], g = setup.gravity, sg = setup.sigma;
  const bool planar = setup.planar();
  const PlanarState& s1 = P.s1;
  Phase1End end;
  P.p1u = phase1Axis(0.0, s1.u, s1.du, P.d1);
  P.p1z = phase1Axis(setup.stand_z, s1.z, s1.dz, P.d1);
  if (planar && ix.hasShapes()) {
    const Poly psi = phase1Shape(P.d1);
    P.p1u = motion(P.p1u.x0, 0.0, P.p1u.acc + sg * x[ix.a1u] * psi);
    P.p1z = motion(P.p1z.x0, 0.0, P.p1z.acc + x[ix.a1z] * psi);
    end.b2u = sg * x[ix.a2u];
    end.b2z = x[ix.a2z];
  }
  end.Fu1 = m * P.p1u.accel(P.d1);
  end.Fz1 = m * (P.p1z.accel(P.d1) + g);
  if (!planar) {
    P.p1th = phase1Free(s1.theta, s1.dtheta, P.d1);
    return end;
  }
  // The lifting pair reaches zero force at T1: the whole wrench passes through the pushing foot.
  const Vec2 r = planeOf(setup, setup.foot_W[setup.push_leg]) - Vec2(s1.u, s1.z);
  const double M_end = setup.kappa * (r.y() * end.Fu1 - r.x() * end.Fz1);
  P.p1th = phase1Rotation(s1.theta, s1.dtheta, M_end / Is1, P.d1);
  if (ix.hasMomentShape()) {
    // Moment shape: zero at both ends, zero angular impulse and first moment (the phase-2 null shape).
    const Poly phi = phase2Shape(P.d1);
    P.p1th = motion(0.0, 0.0, P.p1th.acc + (sg * x[ix.a1th] / kMomentShapePeak) * phi);
  }
  return end;
}

// Legs that lift at T1 (planar: the other pair) start their swing there.
void liftOffSwing(const TaskSetup& setup, const double* x, DecodedPlan* plan) {
  DecodedPlan& P = *plan;
  if (!setup.planar()) return;
  Vec3 q, qd;
  LegPoints pts;
  double excess;
  const int leg = setup.lift_leg;
  stanceLeg(setup, P.s1, leg, &q, &qd, &pts, &excess);
  P.swing[leg] = makeSwing(setup, P.T1, q, qd, leg, pairSwing(setup, x, leg, P.tuck_depth), P.T3);
  P.swing_valid[leg] = true;
}

// Flight: the whole-robot CoM is ballistic, backwards from touchdown. At T3 the legs rest in the landing
// posture, whose composite CoM sits at o3 from B: c3 = B3 + R(theta3) o3, c3' = B3' + theta3' x R o3. Sets the
// CoM at take-off and the flight's angular momentum; returns the first guess of s(T2), which takes the landing
// posture's offset (the lift-off posture's is solved with the rotation).
PlanarState flightStart(const TaskSetup& setup, DecodedPlan* plan) {
  DecodedPlan& P = *plan;
  const double g = setup.gravity;
  const PlanarState& s3 = P.s3;
  computeLandedRest(setup, &P);
  const Vec2 c3 = Vec2(s3.u, s3.z) + setup.toPlane(P.rest.com_landed, 0.0, 0.0, s3.theta);
  const Vec2 cv3 = Vec2(s3.du, s3.dz) + setup.planeVelocity(P.rest.com_landed, Vec3::Zero(), s3.theta, s3.dtheta);
  P.com_vel2 = Vec2(cv3.x(), cv3.y() + g * P.d3);
  P.com2 = Vec2(c3.x() - cv3.x() * P.d3, c3.y() - cv3.y() * P.d3 - 0.5 * g * P.d3 * P.d3);
  PlanarState s2;
  s2.u = P.com2.x() - (c3.x() - s3.u);
  s2.z = P.com2.y() - (c3.y() - s3.z);
  s2.du = P.com_vel2.x() - (cv3.x() - s3.du);
  s2.dz = P.com_vel2.y() - (cv3.y() - s3.dz);
  // Angular momentum in flight from the landing posture (legs at rest relative to the trunk at T3).
  P.flight_L = P.rest.I_landed * s3.dtheta;
  s2.theta = s3.theta - s3.dtheta * P.d3;
  s2.dtheta = s3.dtheta;
  return s2;
}

// The legs that push until T2 (planar: the pushing pair's representative; yaw: all four) and their swings.
struct PushLegs {
  int n = 0;
  std::array<int, kNumLegs> leg{};
  std::array<PairSwing, kNumLegs> swing{};
};

PushLegs pushLegs(const TaskSetup& setup, const double* x, double tuck_depth) {
  PushLegs p;
  const bool planar = setup.planar();
  p.n = planar ? 1 : 4;
  p.leg = {planar ? setup.push_leg : 0, 1, 2, 3};
  for (int i = 0; i < p.n; ++i) p.swing[i] = pairSwing(setup, x, p.leg[i], tuck_depth);
  return p;
}

// The pushing legs' swings from the lift-off state s2.
void makePushSwings(const TaskSetup& setup, const PushLegs& push, const PlanarState& s2, DecodedPlan* plan) {
  DecodedPlan& P = *plan;
  for (int i = 0; i < push.n; ++i) {
    const int leg = push.leg[i];
    Vec3 q, qd;
    LegPoints pts;
    double excess;
    stanceLeg(setup, s2, leg, &q, &qd, &pts, &excess);
    P.swing[leg] = makeSwing(setup, P.T2, q, qd, leg, push.swing[i], P.T3);
    P.swing_valid[leg] = true;
  }
}

// One step of the fixed point: the rotation over the head [T2, t_a] (the tail, after the pushing legs' tuck
// ramp, is given) puts theta(T2); the rate at T2 and the lift-off posture's composite CoM o2 (from B) and its
// rate come with it. Updates *s2; returns the change.
double takeOffStep(const TaskSetup& setup, const DecodedPlan& P, const Swing& push_swing, double tail,
                   int n_head, SwingTermsMemo* lift_memo, PlanarState* state2) {
  PlanarState& s2 = *state2;
  const double L = P.flight_L, t_a = push_swing.t_tucked;
  double rate2;
  Vec3 o2, ov2;
  // A knee-first tuck has a kink where the knee stops: integrate both sides of it separately.
  const double t_k = push_swing.t_knee_tucked;
  const double head = t_k > P.T2 && t_k < t_a
                          ? simpson(setup, P, L, P.T2, t_k, n_head, lift_memo, &rate2, &o2, &ov2) +
                                simpson(setup, P, L, t_k, t_a, n_head, lift_memo)
                          : simpson(setup, P, L, P.T2, t_a, n_head, lift_memo, &rate2, &o2, &ov2);
  const double theta2 = P.s3.theta - head - tail;
  // B = CoM - R o2 and B' = CoM' - theta2' x R o2 - R o2'.
  const double c2 = std::cos(theta2), sn2 = std::sin(theta2);
  const Vec2 b2 = P.com2 - setup.toPlane(o2, 0.0, 0.0, c2, sn2);
  const Vec2 bv2 = P.com_vel2 - setup.planeVelocity(o2, ov2, c2, sn2, rate2);
  const double change = std::abs(theta2 - s2.theta) + std::abs(rate2 - s2.dtheta) * kRateWeight +
                        std::abs(b2.x() - s2.u) + std::abs(b2.y() - s2.z) +
                        kRateWeight * (std::abs(bv2.x() - s2.du) + std::abs(bv2.y() - s2.dz));
  s2.theta = theta2;
  s2.dtheta = rate2;
  s2.u = b2.x();
  s2.z = b2.y();
  s2.du = bv2.x();
  s2.dz = bv2.y();
  return change;
}

// s(T2) from s(T3) by the fixed point lift-off posture <-> state at T2; an unconverged one goes to the residual.
void flightFixedPoint(const TaskSetup& setup, const double* x, DecodedPlan* plan, int flight_intervals) {
  DecodedPlan& P = *plan;
  const bool final_grid = flight_intervals > 0;
  PlanarState s2 = flightStart(setup, &P);
  const PushLegs push = pushLegs(setup, x, P.tuck_depth);
  double tail = 0.0, change = 1.0;
  bool tail_done = false;
  // The lifting pair's swing stays as it is through the iteration: its terms at the head's nodes are kept.
  SwingTermsMemo lift_memo;
  lift_memo.leg = setup.planar() ? setup.lift_leg : -1;
  const double tol = final_grid ? kFixedPointTolFinal : kFixedPointTolCoarse;
  for (int it = 0; it < kFixedPointIterations && change > tol; ++it) {
    makePushSwings(setup, push, s2, &P);
    const Swing& push_swing = P.swing[push.leg[0]];
    // The part of the flight after the pushing legs' tuck ramp does not depend on the iteration.
    if (!tail_done) {
      computeTuckedRest(setup, &P);  // every counted leg's swing is made now
      const int n = final_grid ? flight_intervals : setup.config->flight_rotation_intervals;
      tail = simpson(setup, P, P.flight_L, push_swing.t_tucked, P.T3, n, nullptr);
      tail_done = true;
    }
    const int n_head = final_grid ? kHeadIntervalsFinal : kHeadIntervalsCoarse;
    change = takeOffStep(setup, P, push_swing, tail, n_head, &lift_memo, &s2);
  }
  P.s2 = s2;
  P.residual = change > kUnconvergedChange ? change : 0.0;
  // Planar copies of the representative legs' swings to their partners are made by the rollout.
}

// Boundary check: phase 2 must end in s(T2).
void boundaryCheck(DecodedPlan* plan) {
  DecodedPlan& P = *plan;
  const PlanarState& s2 = P.s2;
  const double d2 = P.d2;
  P.residual += std::abs(P.p2u.pos(d2) - s2.u) + std::abs(P.p2z.pos(d2) - s2.z) +
                std::abs(P.p2th.pos(d2) - s2.theta) +
                kRateWeight * (std::abs(P.p2u.vel(d2) - s2.du) + std::abs(P.p2z.vel(d2) - s2.dz) +
                               std::abs(P.p2th.vel(d2) - s2.dtheta));
  P.ok = finite(s2) && std::isfinite(P.residual);
  if (!P.ok) P.residual = kUndecodableResidual;
}

}  // namespace

void decodeDesign(const TaskSetup& setup, const double* x, DecodedPlan* plan, int flight_intervals) {
  DecodedPlan& P = *plan;
  P = DecodedPlan();
  P.stance_inertia2 = setup.stance_inertia[1];
  boundaryStates(setup, x, &P);
  const decoder::Phase1End end1 = phase1(setup, x, &P);
  liftOffSwing(setup, x, &P);
  flightFixedPoint(setup, x, &P, flight_intervals);
  decoder::solvePhase2(setup, end1, &P);
  boundaryCheck(&P);
}

}  // namespace jump::planner
