#include "jump/joint_energy.h"

namespace jump {

double absoluteJointPower(const JointVector& tau, const JointVector& qd) {
  double p = 0;
  for (int i = 0; i < kNumJoints; ++i) p += std::abs(tau[i] * qd[i]);
  return p;
}

double trajectoryEnergy(const Trajectory& traj) {
  const auto& f = traj.frames;
  return trapezoidEnergy(
      f.size(), [&](std::size_t k) { return f[k].t; },
      [&](std::size_t k) { return absoluteJointPower(f[k].tau_ff, f[k].qd); });
}

}  // namespace jump
