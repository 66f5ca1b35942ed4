#pragma once
// Mini Cheetah leg kinematics (Cheetah-Software conventions): q = (ab/ad, hip, knee); knees bend backwards
// (knee > 0); at q = 0 the leg hangs straight down. All positions in the body frame B.
#include "jump/robot_model.h"

namespace jump {

// Every point of one leg and its foot Jacobian, from the CoM in axes of B (LegKinematics::compute).
struct LegPoints {
  Vec3 abad = Vec3::Zero();  // ab/ad joint (hip offset)
  Vec3 hip = Vec3::Zero();   // hip pitch joint (end of the ab/ad link)
  Vec3 knee = Vec3::Zero();
  Vec3 foot = Vec3::Zero();
  Mat3 J = Mat3::Zero();     // d foot / dq
  // Point velocities in B for a joint speed qd (when compute is given qd).
  Vec3 hip_vel = Vec3::Zero(), knee_vel = Vec3::Zero(), foot_vel = Vec3::Zero();
};

class LegKinematics {
 public:
  explicit LegKinematics(const RobotModel& model);

  // Foot (shank tip) position relative to the leg's ab/ad joint, axes of B.
  Vec3 footInHipFrame(int leg, const Vec3& q) const;
  // Foot position from the CoM, B.
  Vec3 footInBody(int leg, const Vec3& q) const;
  // Knee joint position from the CoM, B.
  Vec3 kneeInBody(int leg, const Vec3& q) const;
  // Hip pitch joint position from the CoM, B (the end of the ab/ad link).
  Vec3 hipPitchInBody(int leg, const Vec3& q) const;
  // J = d footInBody / dq (3x3).
  Mat3 jacobian(int leg, const Vec3& q) const;
  // Inverse kinematics for a foot position from the CoM in B, knee-backwards branch. Returns false (q
  // untouched) when the point is out of reach.
  bool inverse(int leg, const Vec3& foot_B, Vec3* q) const;
  // Distance range of a reachable foot from the hip pitch joint: [|L1 - L2|, L1 + L2].
  double maxReach() const { return l1_ + l2_; }

  // For inner loops (the planner evaluates these ~10^6 times a second): all points and the Jacobian from one
  // set of sines and cosines; with qd, also the point velocities.
  void compute(int leg, const Vec3& q, LegPoints* out, const Vec3* qd = nullptr) const;
  // IK (knee-backwards branch) and, at the solution, the points and the Jacobian from the IK's own sines
  // and cosines (three inverse trigonometric calls in all). q in (-pi, pi]. On failure returns false, q
  // and *out untouched, and *excess > 0 says by how far (m) the point is out of reach.
  bool inverse(int leg, const Vec3& foot_B, Vec3* q, LegPoints* out, double* excess) const;
  double l0() const { return l0_; }
  double l1() const { return l1_; }
  double l2() const { return l2_; }

 private:
  RobotModel model_;
  double l0_, l1_, l2_;
};

}  // namespace jump
