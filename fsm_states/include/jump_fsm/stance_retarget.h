#pragma once
// Stance joint references from where the feet really are. A plan's joint angles put the feet on the plan's
// footprint; a robot that stands a centimetre off it (it was set down there, or a foot slid while standing)
// would, played the plan's joints, have its four legs fight over a body pose none of them agrees with, and
// push off with the wrong moment arms. Instead the feet are measured once at the start of the jump (joint
// angles and IMU attitude) and held fixed in the world; each tick a planted leg's joints get the difference
// between the IK of the planned body pose to that foot and to the plan's own foot, so the trunk follows the
// planned path whatever the footprint. After a foot's planned lift-off its correction fades out, so the swing
// and flight converge to the plan's joints.
#include <array>

#include "jump/leg_kinematics.h"
#include "jump/trajectory.h"

namespace jump::fsm {

class StanceRetarget {
 public:
  // release_time: s, time constant of the correction's fade after a foot's planned lift-off.
  void configure(double release_time) { release_time_ = release_time; }

  // Latches the feet: q_meas are the measured joints, R_tilt the trunk's measured roll and pitch with the
  // plan's start yaw (B -> W), `first` the plan's first frame (its body pose is where the trunk starts),
  // q_footprint the joints that put the plan's feet from that pose (the stand the planner starts from; not
  // first.q, which a refinement may have leant on purpose).
  void capture(const LegKinematics& kin, const JointVector& q_meas, const Mat3& R_tilt, const TrajectoryFrame& first,
               const JointVector& q_footprint);

  // Rewrites `ref` (sampled at trajectory time t, s) for the latched feet: q, qd and the feed-forward torque
  // of the legs the plan holds on the ground; a fading offset on the others. A leg whose foot the IK cannot
  // reach keeps its last correction.
  void apply(const LegKinematics& kin, double t, TrajectoryFrame* ref);

 private:
  std::array<Vec3, kNumLegs> foot_W_{};   // m, measured feet, W of the plan (its first body pose)
  std::array<Vec3, kNumLegs> plan_foot_W_{};  // m, the plan's own feet at its first frame, W
  std::array<Vec3, kNumLegs> offset_q_{}; // rad, last correction of each leg (IK - plan)
  std::array<double, kNumLegs> lift_t_{};  // s, trajectory time the leg's planned contact ended (< 0: planted)
  double release_time_ = 0.05;
};

}  // namespace jump::fsm
