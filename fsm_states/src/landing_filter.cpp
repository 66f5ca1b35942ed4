#include "jump_fsm/landing_filter.h"

#include <cmath>

namespace jump::fsm {

void LandingFilter::configure(double time_constant, double sample_period) {
  // Eq. 16: alpha = exp(-Ts / t).
  alpha_ = std::exp(-sample_period / time_constant);
}

const JointVector& LandingFilter::step(const JointVector& q_ref) {
  for (int j = 0; j < kNumJoints; ++j) q_cmd_[j] = alpha_ * q_cmd_[j] + (1.0 - alpha_) * q_ref[j];
  return q_cmd_;
}

}  // namespace jump::fsm
