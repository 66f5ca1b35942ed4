// B's position and velocity at take-off from the planted legs (leg odometry), for what the controller must know
// of the flight without a body position source: the flight clock of jumps over obstacles (height, vertical
// speed) and the landing's correction toward the target (where B will touch down); docs/controller.md.
//
// One stance tick's odometry velocity comes from one J(q) qd sample: encoder velocity noise goes straight into
// the ballistic propagation of the whole flight. Instead every stance tick is kept as a residual against the
// plan (measured - planned, W), and the estimate at the last tick is the plan there plus a least-squares line
// through the residuals of the last `window` seconds: the plan carries the push's fast acceleration (tens of
// m/s^2, which a fit of the raw samples would smear), the residual (the multibody error) changes slowly.
// Fixed capacity, no allocation.
#pragma once

#include <array>

#include "jump/types.h"

namespace jump::fsm {

struct TakeoffOdometryEstimate {
  bool valid = false;
  double t = 0;                        // s, clock of the last stance sample
  Vec3 position_W = Vec3::Zero();      // m, B at t (W of the plan; z over the take-off ground)
  Vec3 velocity_W = Vec3::Zero();      // m/s, B's velocity at t (W of the plan)
  Vec3 position_error_W = Vec3::Zero();  // m, position_W minus the plan's B at t
  Vec3 velocity_error_W = Vec3::Zero();  // m/s, velocity_W minus the plan's at t
};

class TakeoffOdometry {
 public:
  static constexpr int kCapacity = 128;  // samples kept (window * control rate must fit: the config checks it)

  // window_s > 0: the fit's span; 0 keeps only the last sample (no fit).
  void configure(double window_s) { window_ = window_s; }
  void reset() { size_ = 0; }
  // One stance tick at clock t (s): odometry position and velocity of B (W) and the plan's at the same clock.
  // Samples with a non-finite value are dropped.
  void addSample(double t, const Vec3& p_measured, const Vec3& v_measured, const Vec3& p_planned,
                 const Vec3& v_planned);
  TakeoffOdometryEstimate estimate() const;

 private:
  struct Sample {
    double t;
    Vec3 p_residual, v_residual, p_planned, v_planned;
  };
  const Sample& fromNewest(int k) const { return ring_[(head_ + kCapacity - 1 - k) % kCapacity]; }
  std::array<Sample, kCapacity> ring_{};
  int head_ = 0;  // next write
  int size_ = 0;
  double window_ = 0;
};

}  // namespace jump::fsm
