#include "jump_fsm/takeoff_odometry.h"

#include <cmath>

namespace jump::fsm {

void TakeoffOdometry::addSample(double t, const Vec3& p_measured, const Vec3& v_measured, const Vec3& p_planned,
                                const Vec3& v_planned) {
  if (!std::isfinite(t) || !p_measured.allFinite() || !v_measured.allFinite() || !p_planned.allFinite() ||
      !v_planned.allFinite())
    return;
  ring_[head_] = Sample{t, p_measured - p_planned, v_measured - v_planned, p_planned, v_planned};
  head_ = (head_ + 1) % kCapacity;
  if (size_ < kCapacity) ++size_;
}

TakeoffOdometryEstimate TakeoffOdometry::estimate() const {
  TakeoffOdometryEstimate e;
  if (size_ == 0) return e;
  const Sample& last = fromNewest(0);
  e.valid = true;
  e.t = last.t;
  // Least squares r(t) = a + b (t - t_last) over the window, for every residual; evaluated at t_last (= a).
  double n = 0, st = 0, stt = 0;
  Vec3 sp = Vec3::Zero(), spt = Vec3::Zero(), sv = Vec3::Zero(), svt = Vec3::Zero();
  for (int k = 0; k < size_; ++k) {
    const Sample& s = fromNewest(k);
    const double dt = s.t - last.t;  // <= 0
    if (-dt > window_ + 1e-9) break;
    n += 1;
    st += dt;
    stt += dt * dt;
    sp += s.p_residual;
    spt += s.p_residual * dt;
    sv += s.v_residual;
    svt += s.v_residual * dt;
  }
  const double det = n * stt - st * st;
  e.position_error_W = last.p_residual;
  e.velocity_error_W = last.v_residual;
  if (n >= 3 && det > 1e-12 * n * n) {
    e.position_error_W = (stt * sp - st * spt) / det;
    e.velocity_error_W = (stt * sv - st * svt) / det;
  }
  e.position_W = last.p_planned + e.position_error_W;
  e.velocity_W = last.v_planned + e.velocity_error_W;
  return e;
}

}  // namespace jump::fsm
