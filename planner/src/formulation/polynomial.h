#pragma once
// Small fixed-capacity polynomials in a phase's local time tau (coefficients of tau^k, SI units).
#include <algorithm>
#include <array>

namespace jump::planner {

struct Poly {
  static constexpr int kCapacity = 16;
  std::array<double, kCapacity> c{};
  int n = 0;  // number of coefficients in use (degree n - 1)

  static Poly constant(double v) {
    Poly p;
    p.c[0] = v;
    p.n = 1;
    return p;
  }
  double operator()(double t) const {
    double v = 0;
    for (int k = n - 1; k >= 0; --k) v = v * t + c[k];
    return v;
  }
  // d/dtau
  double derivative(double t) const {
    double v = 0;
    for (int k = n - 1; k >= 1; --k) v = v * t + k * c[k];
    return v;
  }
};

inline Poly operator+(const Poly& a, const Poly& b) {
  Poly r;
  r.n = std::max(a.n, b.n);
  for (int k = 0; k < r.n; ++k) r.c[k] = (k < a.n ? a.c[k] : 0.0) + (k < b.n ? b.c[k] : 0.0);
  return r;
}
inline Poly operator-(const Poly& a, const Poly& b) {
  Poly r;
  r.n = std::max(a.n, b.n);
  for (int k = 0; k < r.n; ++k) r.c[k] = (k < a.n ? a.c[k] : 0.0) - (k < b.n ? b.c[k] : 0.0);
  return r;
}
inline Poly operator*(double s, const Poly& a) {
  Poly r = a;
  for (int k = 0; k < r.n; ++k) r.c[k] *= s;
  return r;
}
inline Poly operator*(const Poly& a, const Poly& b) {
  Poly r;
  if (a.n == 0 || b.n == 0) return r;
  r.n = std::min(Poly::kCapacity, a.n + b.n - 1);
  for (int i = 0; i < a.n; ++i)
    for (int j = 0; j < b.n && i + j < Poly::kCapacity; ++j) r.c[i + j] += a.c[i] * b.c[j];
  return r;
}
// Antiderivative vanishing at tau = 0.
inline Poly integrate(const Poly& a) {
  Poly r;
  r.n = std::min(Poly::kCapacity, a.n + 1);
  for (int k = 0; k + 1 < r.n; ++k) r.c[k + 1] = a.c[k] / (k + 1);
  return r;
}
// A polynomial given in s = tau / d (coefficients of s^k) as one in tau.
inline Poly fromScaled(const double* cs, int n, double d) {
  Poly r;
  r.n = n;
  double scale = 1.0;
  for (int k = 0; k < n; ++k) {
    r.c[k] = cs[k] * scale;
    scale /= d;
  }
  return r;
}

// One axis of motion inside a phase: x(tau) = x0 + v0 tau + double integral of acc.
struct AxisMotion {
  double x0 = 0, v0 = 0;
  Poly acc;
  Poly vel_part, pos_part;  // integrals of acc (filled by finalize)
  void finalize() {
    vel_part = integrate(acc);
    pos_part = integrate(vel_part);
  }
  double pos(double t) const { return x0 + v0 * t + pos_part(t); }
  double vel(double t) const { return v0 + vel_part(t); }
  double accel(double t) const { return acc(t); }
  // pos, vel and accel of a finalized motion at once: their Horner recurrences side by side, each with the
  // operations of its own (pos_part has at least as many coefficients as vel_part, vel_part as acc).
  void state(double t, double* x, double* v, double* a) const {
    double p = 0, w = 0, q = 0;
    int k = pos_part.n - 1;
    for (; k >= vel_part.n; --k) p = p * t + pos_part.c[k];
    for (; k >= acc.n; --k) {
      p = p * t + pos_part.c[k];
      w = w * t + vel_part.c[k];
    }
    for (; k >= 0; --k) {
      p = p * t + pos_part.c[k];
      w = w * t + vel_part.c[k];
      q = q * t + acc.c[k];
    }
    *x = x0 + v0 * t + p;
    *v = v0 + w;
    *a = q;
  }
};

}  // namespace jump::planner
