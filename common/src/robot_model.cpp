#include "jump/robot_model.h"

#include <yaml-cpp/yaml.h>

#include <cmath>

#include "jump/leg_kinematics.h"
#include "jump/yaml_fields.h"

namespace jump {

JointVector RobotModel::standJointVector() const {
  JointVector q{};
  for (int leg = 0; leg < kNumLegs; ++leg) {
    const Vec3 ql = standJointAngles(leg);
    for (int j = 0; j < kJointsPerLeg; ++j) q[leg * 3 + j] = ql[j];
  }
  return q;
}

double RobotModel::standHeight() const {
  LegKinematics kin(*this);
  return -kin.footInBody(kFR, standJointAngles(kFR)).z() + foot_radius;
}

std::string defaultRobotConfigPath() { return std::string(JUMP_CONFIG_DIR) + "/robot/mini_cheetah.yaml"; }

RobotModel loadRobotModel(const std::string& path) {
  const YAML::Node root = loadYamlFile("robot config", path);
  YamlFieldReader r("robot config", path);
  RobotModel m;
  m.name = r.text(root, "name");
  m.mass = r.scalar(root, "mass", 0.1, 1000);
  m.body_inertia_B = r.vec3(root, "body_inertia", 1e-5, 100);
  m.abad_link_length = r.scalar(root, "abad_link_length", 0, 2);
  m.thigh_link_length = r.scalar(root, "thigh_link_length", 0.01, 2);
  m.shank_link_length = r.scalar(root, "shank_link_length", 0.01, 2);
  m.hip_offset_abs = r.vec3(root, "hip_offset", -2, 2);
  m.foot_radius = r.scalar(root, "foot_radius", 0, 0.2);
  m.q_min = r.vec3(root, "joint_position_min", -2 * M_PI, 2 * M_PI);
  m.q_max = r.vec3(root, "joint_position_max", -2 * M_PI, 2 * M_PI);
  m.qd_max = r.vec3(root, "joint_speed_max", 0.1, 1000);
  m.tau_max = r.vec3(root, "joint_torque_max", 0.1, 1000);
  m.gear_ratio = r.vec3(root, "gear_ratio", 0.1, 1000);
  m.friction_coefficient = r.scalar(root, "friction_coefficient", 0.01, 5);
  m.gravity = r.scalar(root, "gravity", 0.1, 100);
  m.stand_q = r.vec3(root, "stand_joint_angles", -2 * M_PI, 2 * M_PI);
  m.trunk_mass = r.scalar(root, "trunk_mass", 0.01, 1000);
  m.abad_link_mass = r.scalar(root, "abad_link_mass", 0, 100);
  m.thigh_mass = r.scalar(root, "thigh_mass", 0, 100);
  m.shank_mass = r.scalar(root, "shank_mass", 0, 100);
  m.trunk_size = r.vec3(root, "trunk_size", 0.01, 5);
  m.rotor_inertia = r.scalar(root, "rotor_inertia", 0, 1);
  m.joint_damping = r.scalar(root, "joint_damping", 0, 100);

  for (int j = 0; j < 3; ++j)
    r.require(m.q_min[j] < m.q_max[j], "joint_position_min[" + std::to_string(j) + "] must be below max");
  // The limits are a left leg's. Only the CAN reply checks mirror ab/ad for the right legs; the controller, the
  // planner and the MuJoCo model apply q_min / q_max to every leg, which agrees only for symmetric ab/ad limits.
  r.require(std::abs(m.q_min[0] + m.q_max[0]) < 1e-12,
            "ab/ad limits must be symmetric (joint_position_min[0] = -joint_position_max[0])");
  for (int j = 0; j < 3; ++j)
    r.require(m.stand_q[j] >= m.q_min[j] && m.stand_q[j] <= m.q_max[j],
              "stand_joint_angles[" + std::to_string(j) + "] outside the joint limits");
  const double split = m.trunk_mass + 4 * (m.abad_link_mass + m.thigh_mass + m.shank_mass);
  r.require(std::abs(split - m.mass) < 1e-6 * std::max(1.0, m.mass),
            "trunk_mass + 4 (abad_link_mass + thigh_mass + shank_mass) = " + std::to_string(split) +
                " must equal mass = " + std::to_string(m.mass));
  r.finish();
  return m;
}

}  // namespace jump
