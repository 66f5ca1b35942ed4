#pragma once
// The robot's parameters, read once from a validated YAML file (config/robot/mini_cheetah.yaml).
#include <string>

#include "jump/types.h"

namespace jump {

struct RobotModel {
  std::string name;
  // Single rigid body (paper Table I).
  double mass = 0;            // kg, whole robot
  Vec3 body_inertia_B;        // kg m^2, diagonal in the body frame
  // Leg geometry.
  double abad_link_length = 0;   // m (L0)
  double thigh_link_length = 0;  // m (L1)
  double shank_link_length = 0;  // m (L2)
  Vec3 hip_offset_abs;           // m, |ab/ad joint position| from the CoM in B; signed per leg by hipOffset()
  double foot_radius = 0;        // m
  // Limits per joint type (ab/ad, hip, knee).
  Vec3 q_min, q_max;    // rad
  Vec3 qd_max;          // rad/s
  Vec3 tau_max;         // Nm
  Vec3 gear_ratio;
  double friction_coefficient = 0;  // mu of the real ground
  double gravity = 9.81;            // m/s^2
  Vec3 stand_q;                     // rad, per joint type (ab/ad as for a left leg)
  // Multibody split for the simulator.
  double trunk_mass = 0, abad_link_mass = 0, thigh_mass = 0, shank_mass = 0;  // kg
  Vec3 trunk_size;          // m, box (x, y, z)
  double rotor_inertia = 0; // kg m^2
  double joint_damping = 0; // N m s / rad

  // Ab/ad joint position of `leg` from the CoM, body frame.
  Vec3 hipOffset(int leg) const {
    return Vec3(frontSign(leg) * hip_offset_abs.x(), sideSign(leg) * hip_offset_abs.y(), hip_offset_abs.z());
  }
  // Stand joint angles of `leg` (ab/ad mirrored by side).
  Vec3 standJointAngles(int leg) const {
    return Vec3(sideSign(leg) * stand_q.x(), stand_q.y(), stand_q.z());
  }
  JointVector standJointVector() const;
  // CoM height above flat ground when standing with stand_q (feet touching, body level).
  double standHeight() const;
};

// Reads and validates a robot YAML; throws ConfigError listing every missing or invalid field.
RobotModel loadRobotModel(const std::string& path);
// The shipped default: $JUMP_CONFIG_DIR/robot/mini_cheetah.yaml.
std::string defaultRobotConfigPath();

}  // namespace jump
