#include "jump/robot_model.h"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <sstream>
#include <vector>

#include "jump/leg_kinematics.h"

namespace jump {
namespace {

// Collects every problem in the file, then fails once with the whole list.
class FieldReader {
 public:
  FieldReader(const YAML::Node& root, std::string path) : root_(root), path_(std::move(path)) {}

  double scalar(const char* key, double lo, double hi) {
    const YAML::Node n = root_[key];
    if (!n) return missing(key), 0.0;
    try {
      double v = n.as<double>();
      if (!std::isfinite(v) || v < lo || v > hi) {
        std::ostringstream os;
        os << key << " = " << v << " outside [" << lo << ", " << hi << "]";
        errors_.push_back(os.str());
      }
      return v;
    } catch (const YAML::Exception&) {
      errors_.push_back(std::string(key) + " is not a number");
      return 0.0;
    }
  }

  Vec3 vec3(const char* key, double lo, double hi) {
    const YAML::Node n = root_[key];
    if (!n) return missing(key), Vec3::Zero();
    if (!n.IsSequence() || n.size() != 3) {
      errors_.push_back(std::string(key) + " must be a list of 3 numbers");
      return Vec3::Zero();
    }
    Vec3 v;
    for (int i = 0; i < 3; ++i) {
      try {
        v[i] = n[i].as<double>();
      } catch (const YAML::Exception&) {
        errors_.push_back(std::string(key) + "[" + std::to_string(i) + "] is not a number");
        v[i] = 0;
        continue;
      }
      if (!std::isfinite(v[i]) || v[i] < lo || v[i] > hi) {
        std::ostringstream os;
        os << key << "[" << i << "] = " << v[i] << " outside [" << lo << ", " << hi << "]";
        errors_.push_back(os.str());
      }
    }
    return v;
  }

  std::string text(const char* key) {
    const YAML::Node n = root_[key];
    if (!n) return missing(key), std::string();
    return n.as<std::string>();
  }

  void require(bool ok, const std::string& what) {
    if (!ok) errors_.push_back(what);
  }

  void finish() const {
    if (errors_.empty()) return;
    std::ostringstream os;
    os << "invalid robot config " << path_ << ":";
    for (const auto& e : errors_) os << "\n  - " << e;
    throw ConfigError(os.str());
  }

 private:
  void missing(const char* key) { errors_.push_back(std::string("missing field '") + key + "'"); }
  YAML::Node root_;
  std::string path_;
  std::vector<std::string> errors_;
};

}  // namespace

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
  YAML::Node root;
  try {
    root = YAML::LoadFile(path);
  } catch (const YAML::Exception& e) {
    throw ConfigError("cannot read robot config " + path + ": " + e.what());
  }
  FieldReader r(root, path);
  RobotModel m;
  m.name = r.text("name");
  m.mass = r.scalar("mass", 0.1, 1000);
  m.body_inertia_B = r.vec3("body_inertia", 1e-5, 100);
  m.abad_link_length = r.scalar("abad_link_length", 0, 2);
  m.thigh_link_length = r.scalar("thigh_link_length", 0.01, 2);
  m.shank_link_length = r.scalar("shank_link_length", 0.01, 2);
  m.hip_offset_abs = r.vec3("hip_offset", -2, 2);
  m.foot_radius = r.scalar("foot_radius", 0, 0.2);
  m.q_min = r.vec3("joint_position_min", -2 * M_PI, 2 * M_PI);
  m.q_max = r.vec3("joint_position_max", -2 * M_PI, 2 * M_PI);
  m.qd_max = r.vec3("joint_speed_max", 0.1, 1000);
  m.tau_max = r.vec3("joint_torque_max", 0.1, 1000);
  m.gear_ratio = r.vec3("gear_ratio", 0.1, 1000);
  m.friction_coefficient = r.scalar("friction_coefficient", 0.01, 5);
  m.gravity = r.scalar("gravity", 0.1, 100);
  m.stand_q = r.vec3("stand_joint_angles", -2 * M_PI, 2 * M_PI);
  m.trunk_mass = r.scalar("trunk_mass", 0.01, 1000);
  m.abad_link_mass = r.scalar("abad_link_mass", 0, 100);
  m.thigh_mass = r.scalar("thigh_mass", 0, 100);
  m.shank_mass = r.scalar("shank_mass", 0, 100);
  m.trunk_size = r.vec3("trunk_size", 0.01, 5);
  m.rotor_inertia = r.scalar("rotor_inertia", 0, 1);
  m.joint_damping = r.scalar("joint_damping", 0, 100);

  for (int j = 0; j < 3; ++j)
    r.require(m.q_min[j] < m.q_max[j], "joint_position_min[" + std::to_string(j) + "] must be below max");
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
