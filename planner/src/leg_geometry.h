#pragma once
// Fast leg kinematics for the planner's inner loop: the formulas of common's LegKinematics (Cheetah-
// Software convention) evaluated once per (leg, q) with shared trigonometry, plus point velocities.
// All positions from the CoM (body-frame origin), axes of B. test_leg_geometry checks it against
// jump::LegKinematics.
#include "jump/robot_model.h"

namespace jump::planner {

struct LegPoints {
  Vec3 abad = Vec3::Zero();  // ab/ad joint (hip offset)
  Vec3 hip = Vec3::Zero();   // hip pitch joint (end of the ab/ad link)
  Vec3 knee = Vec3::Zero();
  Vec3 foot = Vec3::Zero();
  Mat3 J = Mat3::Zero();     // d foot / dq
  // Velocities in B for a joint speed qd (filled by withVelocity).
  Vec3 hip_vel = Vec3::Zero(), knee_vel = Vec3::Zero(), foot_vel = Vec3::Zero();
};

class LegGeometry {
 public:
  explicit LegGeometry(const RobotModel& model);
  // Points and Jacobian; with qd given, also the point velocities.
  void compute(int leg, const Vec3& q, LegPoints* out, const Vec3* qd = nullptr) const;
  // IK for a foot position in B, knee-backwards branch. On failure returns false and *excess > 0 says by
  // how far (m) the point is out of reach.
  bool inverse(int leg, const Vec3& foot_B, Vec3* q, double* excess) const;
  double l0() const { return l0_; }
  double l1() const { return l1_; }
  double l2() const { return l2_; }

 private:
  Vec3 hip_abs_;
  double l0_, l1_, l2_;
};

}  // namespace jump::planner
