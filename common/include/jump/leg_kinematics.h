#pragma once
// Mini Cheetah leg kinematics (Cheetah-Software conventions): q = (ab/ad, hip, knee); knees bend backwards
// (knee > 0); at q = 0 the leg hangs straight down. All positions in the body frame B.
#include "jump/robot_model.h"

namespace jump {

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

 private:
  RobotModel model_;
  double l0_, l1_, l2_;
};

}  // namespace jump
