#include "jump/robot_model.h"

#include <yaml-cpp/yaml.h>

#include <cmath>

#include <Eigen/Eigenvalues>

#include "jump/config_dir.h"
#include "jump/composite_inertia.h"
#include "jump/leg_kinematics.h"
#include "jump/yaml_fields.h"

namespace jump {

JointVector RobotModel::standJointVector() const {
  JointVector q{};
  for (int leg = 0; leg < kNumLegs; ++leg) {
    const Vec3 ql = standJointAngles(leg);
    for (int j = 0; j < kJointsPerLeg; ++j) q[jointIndex(leg, j)] = ql[j];
  }
  return q;
}

LinkInertial RobotModel::legLink(int leg, int link) const {
  LinkInertial l = leg_links[link];
  if (sideSign(leg) < 0) {
    const Mat3 mirror = Vec3(1, -1, 1).asDiagonal();
    l.com = mirror * l.com;
    l.inertia = mirror * l.inertia * mirror;
  }
  return l;
}

double RobotModel::legMass() const {
  double m = 0;
  for (const LinkInertial& l : leg_links) m += l.mass;
  return m;
}

double RobotModel::standHeight() const {
  LegKinematics kin(*this);
  return -kin.footInBody(kFR, standJointAngles(kFR)).z() + foot_radius;
}

std::string defaultRobotConfigPath() { return ::jump::configDir() + "/robot/mini_cheetah.yaml"; }

namespace {

// A link entry {mass, com, inertia: [xx, yy, zz, xy, xz, yz]}: a positive definite inertia whose principal
// moments obey the triangle inequality (a physical rigid body; MuJoCo refuses others).
LinkInertial readLink(YamlFieldReader& r, const YAML::Node& links, const char* key) {
  const std::string name = std::string("leg_links.") + key;
  LinkInertial l;
  const YAML::Node n = r.section(links, key);
  l.mass = r.scalar(n, "mass", 1e-4, 100, (name + ".mass").c_str());
  l.com = r.vec3(n, "com", -1, 1, (name + ".com").c_str());
  double i[6] = {0, 0, 0, 0, 0, 0};
  r.numbers(n, "inertia", i, 6, -1, 1, (name + ".inertia").c_str());
  l.inertia << i[0], i[3], i[4], i[3], i[1], i[5], i[4], i[5], i[2];
  r.rejectUnknownKeys(n);
  const Eigen::SelfAdjointEigenSolver<Mat3> eig(l.inertia);
  const Vec3 p = eig.eigenvalues();  // ascending
  r.require(p[0] > 0 && p[0] + p[1] >= p[2] * (1 - 1e-9),
            name + ".inertia must be positive definite with principal moments obeying the triangle inequality");
  return l;
}

}  // namespace

RobotModel loadRobotModel(const std::string& path) {
  const YAML::Node root = loadYamlFile("robot config", path);
  YamlFieldReader r("robot config", path);
  RobotModel m;
  m.name = r.text(root, "name");
  m.mass = r.scalar(root, "mass", 0.1, 1000);
  m.abad_link_length = r.scalar(root, "abad_link_length", 0.005, 2);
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
  const YAML::Node links = r.section(root, "leg_links");
  m.leg_links[kAbadLink] = readLink(r, links, "abad");
  m.leg_links[kThighLink] = readLink(r, links, "thigh");
  m.leg_links[kShankLink] = readLink(r, links, "shank");
  r.rejectUnknownKeys(links);
  m.trunk_inertia_B = r.vec3(root, "trunk_inertia", 1e-6, 100);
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
  m.trunk_mass = m.mass - kNumLegs * m.legMass();
  r.require(m.trunk_mass > 0.05 * m.mass, "the legs' links (4 x " + std::to_string(m.legMass()) +
                                              " kg) leave no trunk of the robot's mass " + std::to_string(m.mass));
  const Vec3& t = m.trunk_inertia_B;
  r.require(t.x() + t.y() >= t.z() && t.y() + t.z() >= t.x() && t.z() + t.x() >= t.y(),
            "trunk_inertia must obey the triangle inequality (a physical rigid body)");
  r.rejectUnknownKeys(root);
  r.finish();
  m.body_inertia_B = compositeInertia(m, m.standJointVector()).diagonal();
  return m;
}

}  // namespace jump
