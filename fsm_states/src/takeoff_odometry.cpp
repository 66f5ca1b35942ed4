#include "jump_fsm/takeoff_odometry.h"

#include <cmath>

namespace jump::fsm {

void TakeoffOdometry::addSample(double t, double z_measured, double vz_measured, double z_planned, double vz_planned) {
  if (!std::isfinite(t) || !std::isfinite(z_measured) || !std::isfinite(vz_measured) || !std::isfinite(z_planned) ||
      !std::isfinite(vz_planned))
    return;
  ring_[head_] = Sample{t, z_measured - z_planned, vz_measured - vz_planned, z_planned, vz_planned};
  head_ = (head_ + 1) % kCapacity;
  if (size_ < kCapacity) ++size_;
}

TakeoffOdometryEstimate TakeoffOdometry::estimate() const {
  TakeoffOdometryEstimate e;
  if (size_ == 0) return e;
  const Sample& last = fromNewest(0);
  e.valid = true;
  e.t = last.t;
  // Least squares r(t) = a + b (t - t_last) over the window, for both residuals; evaluated at t_last (= a).
  double n = 0, st = 0, stt = 0, sz = 0, szt = 0, sv = 0, svt = 0;
  for (int k = 0; k < size_; ++k) {
    const Sample& s = fromNewest(k);
    const double dt = s.t - last.t;  // <= 0
    if (-dt > window_ + 1e-9) break;
    n += 1;
    st += dt;
    stt += dt * dt;
    sz += s.z_residual;
    szt += s.z_residual * dt;
    sv += s.vz_residual;
    svt += s.vz_residual * dt;
  }
  const double det = n * stt - st * st;
  double z_res = last.z_residual, vz_res = last.vz_residual;
  if (n >= 3 && det > 1e-12 * n * n) {
    z_res = (stt * sz - st * szt) / det;
    vz_res = (stt * sv - st * svt) / det;
  }
  e.z = last.z_planned + z_res;
  e.vz = last.vz_planned + vz_res;
  return e;
}

}  // namespace jump::fsm
