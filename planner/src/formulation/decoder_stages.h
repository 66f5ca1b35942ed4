// The design decoder's stages and helpers (design_decoder.cpp runs them in order): the GRF polynomials of the
// phases (grf_polynomials.cpp), the flight swings (flight_swing.cpp) and phase 2 (phase2_solve.cpp).
#pragma once

#include <array>

#include "formulation/jump_model.h"

namespace jump::planner::decoder {

// Peak of |phi| on [0, 1] for the null shape phi(s) = s (1 - s)(s^2 - s + 1/5) (at s = 1/2): the phase-1
// moment shape's amplitude is per unit peak.
constexpr double kMomentShapePeak = 0.0125;
// Rate errors weigh this much against angle and position errors in the fixed point's change and the residual.
constexpr double kRateWeight = 0.01;

// Phase 1 axis from rest: acc(s) = a1 s + a2 s^2 (s = t / d), reaching (x1, v1) from (x0, 0).
AxisMotion phase1Axis(double x0, double x1, double v1, double d);
// Phase 1 rotation from rest: acc(s) = b1 s + b2 s^2 + b3 s^3 with acc(1) = acc_end.
AxisMotion phase1Rotation(double th1, double w1, double acc_end, double d);
// Phase 1 rotation without an end condition (yaw spin): acc(s) = a1 s + a2 s^2.
AxisMotion phase1Free(double th1, double w1, double d);
// Phase 2 "force per mass" f(s) = p0 + p1 s + p2 s^2 + p3 s^3 with f(0) = f0, f(1) = 0, and the impulse
// conditions of (x0, v0) -> (x1, v1) under a constant extra acceleration -g_axis.
Poly phase2Force(double f0, double x0, double v0, double x1, double v1, double g_axis, double d);
// The phase-2 null shape phi (zero at both ends, zero impulse and zero first moment).
Poly phase2Shape(double d);
// Unit-peak shapes: phase 1 psi(s) = s - 4 s^2 + 10/3 s^3; phase 2 phi2(s) = s (1 - s)(s - 1/2)(s^2 - s + 1/7).
Poly phase1Shape(double d);
Poly phase2SecondShape(double d);
AxisMotion motion(double x0, double v0, const Poly& acc);
// In-plane (u, z) of a world point.
inline Vec2 planeOf(const TaskSetup& setup, const Vec3& p_W) { return Vec2(p_W.dot(setup.axis_u_W), p_W.z()); }

// How one pair folds in flight: tuck depth, full-tuck posture and untuck lead (the config's, or the
// obstacle-swing design entries).
struct PairSwing {
  double depth = 0;
  Vec3 q_tuck_full = Vec3::Zero();
  double lead = 0;
  bool hip_as_given = false;     // jump over obstacles: the tuck hip is q_tuck_full's, the depth folds the knee
  bool ramp_whole_lead = false;  // jump over obstacles: the untuck ramps over the whole lead
};
PairSwing pairSwing(const TaskSetup& setup, const double* x, int leg, double depth);
Swing makeSwing(const TaskSetup& setup, double t0, const Vec3& q0, const Vec3& qd0, int leg, const PairSwing& ps,
                double T3);
// Simpson's rule for the rotation over [a, b] with n intervals; *rate_a (if given) receives the rate at a, and
// *com_a, *com_vel_a (if given) the composite CoM from B and its rate there.
double simpson(const TaskSetup& setup, const DecodedPlan& plan, double L, double a, double b, int n,
               SwingTermsMemo* memo, double* rate_a = nullptr, Vec3* com_a = nullptr, Vec3* com_vel_a = nullptr);

// What phase 1 hands to phase 2: the net force at T1 and the phase-2 force shape amplitudes.
struct Phase1End {
  double Fu1 = 0, Fz1 = 0;
  double b2u = 0, b2z = 0;
};
// Phase 2 from s1 to s2 (both set), continuous with phase 1's force; adds a solver failure to the residual.
void solvePhase2(const TaskSetup& setup, const Phase1End& end1, DecodedPlan* plan);

}  // namespace jump::planner::decoder
