#pragma once
// Small interpolation helpers.
#include <algorithm>
#include <cmath>

namespace jump {

inline double lerp(double a, double b, double s) { return a + (b - a) * s; }
inline double clamp01(double s) { return std::min(1.0, std::max(0.0, s)); }
// Cubic ease 3s^2 - 2s^3: zero slope at both ends.
inline double smoothstep(double s) {
  s = clamp01(s);
  return s * s * (3.0 - 2.0 * s);
}
// Quintic ease 6s^5 - 15s^4 + 10s^3: zero slope and curvature at both ends.
inline double smootherstep(double s) {
  s = clamp01(s);
  return s * s * s * (s * (6.0 * s - 15.0) + 10.0);
}
inline double smootherstepDerivative(double s) {
  if (s <= 0.0 || s >= 1.0) return 0.0;
  return 30.0 * s * s * (s - 1.0) * (s - 1.0);
}
// Index i and fraction s such that t lies in [t0 + i dt, t0 + (i + 1) dt], clamped to [0, n - 1].
inline void uniformBracket(double t, double t0, double dt, int n, int* i, double* s) {
  if (n <= 1) {
    *i = 0;
    *s = 0.0;
    return;
  }
  double x = (t - t0) / dt;
  // Not-a-number (t or dt) counts as before the start: converting it to an index is undefined behaviour.
  if (!(x > 0.0)) {
    *i = 0;
    *s = 0.0;
  } else if (x >= n - 1) {
    *i = n - 2;
    *s = 1.0;
  } else {
    *i = static_cast<int>(std::floor(x));
    *s = x - *i;
  }
}

}  // namespace jump
