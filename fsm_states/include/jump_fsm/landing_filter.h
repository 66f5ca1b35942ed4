#pragma once
// Paper Eq. 16, the landing low-pass on the joint command, alpha = exp(-Ts / t).
//
// Read as the standard first-order low-pass with time constant t (s) sampled every Ts (the control
// period): q_cmd[k] = alpha q_cmd[k-1] + (1 - alpha) q_ref[k]. In the paper's form
// q_cmd = q (1 - alpha) + q_ref alpha the roles of the two inputs are swapped: with alpha = exp(-Ts/t)
// close to 1 at 1 kHz, weighting the new reference by alpha would filter almost nothing (a time constant
// of about Ts / -ln(1 - alpha)). The filter starts from the measured joint angles at touchdown, so the
// command begins where the legs are and moves smoothly toward the landing reference. Because t is in
// seconds and alpha is computed from the actual Ts, the response is the same at 1 kHz and 500 Hz.
#include "jump/types.h"

namespace jump::fsm {

class LandingFilter {
 public:
  LandingFilter() = default;
  LandingFilter(double time_constant, double sample_period) { configure(time_constant, sample_period); }
  void configure(double time_constant, double sample_period);
  double alpha() const { return alpha_; }
  void reset(const JointVector& q_start) { q_cmd_ = q_start; }
  // One step toward q_ref; returns the filtered command.
  const JointVector& step(const JointVector& q_ref);
  const JointVector& value() const { return q_cmd_; }

 private:
  double alpha_ = 0;
  JointVector q_cmd_{};
};

}  // namespace jump::fsm
