// B's height and vertical velocity at take-off from the planted legs (leg odometry), for the flight clock of
// jumps over obstacles when no body position source exists (docs/controller.md "Jumps over obstacles").
//
// One stance tick's odometry velocity comes from one J(q) qd sample: encoder velocity noise goes straight into
// the ballistic propagation of the whole flight. Instead every stance tick is kept as a residual against the
// plan (measured - planned, W), and the estimate at the last tick is the plan there plus a least-squares line
// through the residuals of the last `window` seconds: the plan carries the push's fast acceleration (tens of
// m/s^2, which a fit of the raw samples would smear), the residual (the multibody error) changes slowly.
// Fixed capacity, no allocation.
#pragma once

#include <array>

namespace jump::fsm {

struct TakeoffOdometryEstimate {
  bool valid = false;
  double t = 0;   // s, clock of the last stance sample
  double z = 0;   // m, B's height over the take-off ground at t (W)
  double vz = 0;  // m/s, B's vertical velocity at t (W, up positive)
};

class TakeoffOdometry {
 public:
  static constexpr int kCapacity = 128;  // samples kept (window * control rate must fit: the config checks it)

  // window_s > 0: the fit's span; 0 keeps only the last sample (no fit).
  void configure(double window_s) { window_ = window_s; }
  void reset() { size_ = 0; }
  // One stance tick at clock t (s): odometry z, vz (W) and the plan's z, vz at the same clock. Non-finite
  // samples are dropped.
  void addSample(double t, double z_measured, double vz_measured, double z_planned, double vz_planned);
  TakeoffOdometryEstimate estimate() const;

 private:
  struct Sample {
    double t, z_residual, vz_residual, z_planned, vz_planned;
  };
  const Sample& fromNewest(int k) const { return ring_[(head_ + kCapacity - 1 - k) % kCapacity]; }
  std::array<Sample, kCapacity> ring_{};
  int head_ = 0;  // next write
  int size_ = 0;
  double window_ = 0;
};

}  // namespace jump::fsm
