#pragma once
// Basic types and leg conventions shared by every part of the project.
#include <Eigen/Dense>
#include <array>
#include <stdexcept>
#include <string>

namespace jump {

using Vec2 = Eigen::Vector2d;
using Vec3 = Eigen::Vector3d;
using Mat3 = Eigen::Matrix3d;
using Quat = Eigen::Quaterniond;

constexpr int kNumLegs = 4;
constexpr int kJointsPerLeg = 3;
constexpr int kNumJoints = kNumLegs * kJointsPerLeg;

// Cheetah-Software leg order.
enum Leg : int { kFR = 0, kFL = 1, kRR = 2, kRL = 3 };
// Joint order within a leg.
enum JointType : int { kAbad = 0, kHip = 1, kKnee = 2 };

inline const char* legName(int leg) {
  static constexpr const char* kNames[kNumLegs] = {"FR", "FL", "RR", "RL"};
  return kNames[leg];
}
// +1 for left legs (FL, RL), -1 for right legs (FR, RR): Cheetah-Software getSideSign.
inline double sideSign(int leg) { return (leg == kFR || leg == kRR) ? -1.0 : 1.0; }
// +1 for front legs, -1 for rear legs.
inline double frontSign(int leg) { return (leg == kFR || leg == kFL) ? 1.0 : -1.0; }

using JointVector = std::array<double, kNumJoints>;  // indexed jointIndex(leg, joint)

// Position of joint `joint` of leg `leg` in a 12-joint vector (legs FR FL RR RL, joints ab/ad hip knee).
constexpr int jointIndex(int leg, int joint) { return leg * kJointsPerLeg + joint; }
// Leg `leg`'s three joints of a 12-joint vector, and their write-back.
template <class Vector12>
Vec3 legJoints(const Vector12& v, int leg) {
  return Vec3(v[jointIndex(leg, kAbad)], v[jointIndex(leg, kHip)], v[jointIndex(leg, kKnee)]);
}
template <class Vector12>
void setLegJoints(Vector12* v, int leg, const Vec3& q) {
  for (int j = 0; j < kJointsPerLeg; ++j) (*v)[jointIndex(leg, j)] = q[j];
}

// Thrown for invalid configuration or input files; the message names every problem found.
class ConfigError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace jump
