#pragma once
// The energy cost of a jump (paper Eq. 12; LibraryEntry::optimal_energy_cost): the motors' absolute mechanical
// work, the integral over time of sum_j |tau_j qd_j|, by the trapezoid rule over the samples. The planner scores
// its rollout samples with it, and a trajectory's frames (tau_ff, qd) give the same integral on the frame grid.
#include <cmath>
#include <cstddef>

#include "jump/trajectory.h"

namespace jump {

// J from n samples: time(k) in s (increasing), power(k) in W.
template <class Time, class Power>
double trapezoidEnergy(std::size_t n, const Time& time, const Power& power) {
  double e = 0, prev = n == 0 ? 0.0 : power(0);
  for (std::size_t k = 1; k < n; ++k) {
    const double p = power(k);
    e += 0.5 * (p + prev) * (time(k) - time(k - 1));
    prev = p;
  }
  return e;
}

// W: sum over the 12 joints of |tau qd|.
double absoluteJointPower(const JointVector& tau, const JointVector& qd);
// J: the energy of a trajectory's frames (feed-forward torques and joint speeds), over its whole length.
double trajectoryEnergy(const Trajectory& traj);

}  // namespace jump
