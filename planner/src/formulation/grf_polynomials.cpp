// The phases' GRF polynomials (paper Eq. 11, extended: docs/formulation.md, "Closed form"): per-axis motions
// from boundary conditions, and the null shapes whose amplitudes the design adds.
#include <Eigen/Dense>
#include <algorithm>
#include <cmath>

#include "formulation/decoder_stages.h"

namespace jump::planner::decoder {
namespace {

// Samples of [0, 1] on which a shape's peak is taken.
constexpr int kShapePeakSamples = 200;

// [int_0^1 s^k, int_0^1 (1 - s) s^k, s^k at 1] for k = 1, 2, 3.
const Eigen::Matrix3d& cubicConditionsInverse() {
  static const Eigen::Matrix3d inv = [] {
    Eigen::Matrix3d K;
    K << 1.0 / 2, 1.0 / 3, 1.0 / 4, 1.0 / 6, 1.0 / 12, 1.0 / 20, 1.0, 1.0, 1.0;
    return Eigen::Matrix3d(K.inverse());
  }();
  return inv;
}

// Unit-peak shapes that change no boundary condition (docs/formulation.md, "shape parameters"):
//  phase 1: psi(s) = s - 4 s^2 + 10/3 s^3 (zero at s = 0, zero impulse and first moment over the phase);
//  phase 2: phi2(s) = s (1 - s)(s - 1/2)(s^2 - s + 1/7) (zero at both ends, zero impulse and first moment).
double shapePeak(const double* cs, int n) {
  double peak = 0;
  for (int i = 0; i <= kShapePeakSamples; ++i) {
    const double u = i / static_cast<double>(kShapePeakSamples);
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

}  // namespace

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

AxisMotion phase1Rotation(double th1, double w1, double acc_end, double d) {
  const Eigen::Vector3d rhs(w1 / d, th1 / (d * d), acc_end);
  const Eigen::Vector3d b = cubicConditionsInverse() * rhs;
  const double cs[4] = {0.0, b[0], b[1], b[2]};
  AxisMotion m;
  m.acc = fromScaled(cs, 4, d);
  m.finalize();
  return m;
}

AxisMotion phase1Free(double th1, double w1, double d) { return phase1Axis(0.0, th1, w1, d); }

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

}  // namespace jump::planner::decoder
