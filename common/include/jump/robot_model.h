#pragma once
// The robot's parameters, read once from a validated YAML file (config/robot/mini_cheetah.yaml).
#include <array>
#include <string>

#include "jump/config_dir.h"
#include "jump/types.h"

namespace jump {

// Leg link indices in RobotModel::leg_links: each link turns with the joint of the same index.
enum LegLink { kAbadLink = 0, kThighLink = 1, kShankLink = 2 };

// One rigid link: mass, centre of mass and inertia about that centre, in the link's own joint frame (origin at
// its joint, axes of B at zero joint angles).
struct LinkInertial {
  double mass = 0;               // kg
  Vec3 com = Vec3::Zero();       // m
  Mat3 inertia = Mat3::Zero();   // kg m^2, about com
};

struct RobotModel {
  std::string name;
  double mass = 0;            // kg, whole robot (paper Table I)
  // Whole-robot inertia about the whole-robot CoM at the stand, diagonal of axes of B: computed by
  // loadRobotModel from the links (jump::compositeInertia), the rigid body of the planner's stance phases.
  Vec3 body_inertia_B;        // kg m^2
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
  // Multibody mass model (planner composite inertia, MuJoCo model, controller): the links of a LEFT leg
  // (LegLink order); legLink() mirrors them for a right leg. The trunk is centred at B.
  std::array<LinkInertial, kJointsPerLeg> leg_links;
  double trunk_mass = 0;    // kg: mass - 4 x the leg's links (computed by loadRobotModel)
  Vec3 trunk_inertia_B;     // kg m^2, principal inertia about B, axes of B
  Vec3 trunk_size;          // m, box (x, y, z) of the trunk's collision geom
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
  // Link `link` (LegLink) of `leg`: a right leg mirrors the left leg's y (CoM y, products xy and yz).
  LinkInertial legLink(int leg, int link) const;
  double legMass() const;  // kg, one leg's links
  // CoM height above flat ground when standing with stand_q (feet touching, body level).
  double standHeight() const;
};

// Reads and validates a robot YAML; throws ConfigError listing every missing or invalid field.
RobotModel loadRobotModel(const std::string& path);
// The shipped default: configDir() + "/robot/mini_cheetah.yaml" (jump/config_dir.h).
std::string defaultRobotConfigPath();

}  // namespace jump
