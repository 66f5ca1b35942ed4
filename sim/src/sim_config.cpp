#include "jump_sim/sim_config.h"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <sstream>
#include <vector>

namespace jump::sim {
namespace {

// Collects every problem, then fails once with the list.
class Reader {
 public:
  explicit Reader(std::string path) : path_(std::move(path)) {}

  YAML::Node section(const YAML::Node& root, const char* key) {
    YAML::Node n = root[key];
    if (!n || !n.IsMap()) errors_.push_back(std::string("missing section '") + key + "'");
    return n;
  }
  double number(const YAML::Node& parent, const char* key, double lo, double hi) {
    if (!parent || !parent.IsMap()) return 0.0;
    const YAML::Node n = parent[key];
    if (!n) return missing(key), 0.0;
    try {
      const double v = n.as<double>();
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
  void numbers(const YAML::Node& parent, const char* key, double* out, int count, double lo, double hi) {
    if (!parent || !parent.IsMap()) return;
    const YAML::Node n = parent[key];
    if (!n) return missing(key);
    if (!n.IsSequence() || static_cast<int>(n.size()) != count) {
      errors_.push_back(std::string(key) + " must be a list of " + std::to_string(count) + " numbers");
      return;
    }
    for (int i = 0; i < count; ++i) {
      try {
        out[i] = n[i].as<double>();
        if (!std::isfinite(out[i]) || out[i] < lo || out[i] > hi) {
          std::ostringstream os;
          os << key << "[" << i << "] = " << out[i] << " outside [" << lo << ", " << hi << "]";
          errors_.push_back(os.str());
        }
      } catch (const YAML::Exception&) {
        errors_.push_back(std::string(key) + "[" + std::to_string(i) + "] is not a number");
      }
    }
  }
  std::string choice(const YAML::Node& parent, const char* key, const std::vector<std::string>& allowed) {
    if (!parent || !parent.IsMap()) return allowed.front();
    const YAML::Node n = parent[key];
    if (!n) return missing(key), allowed.front();
    const std::string v = n.as<std::string>();
    for (const auto& a : allowed)
      if (v == a) return v;
    std::string list;
    for (const auto& a : allowed) list += (list.empty() ? "" : " | ") + a;
    errors_.push_back(std::string(key) + " = '" + v + "' is not one of " + list);
    return allowed.front();
  }
  bool flag(const YAML::Node& parent, const char* key) {
    if (!parent || !parent.IsMap()) return false;
    const YAML::Node n = parent[key];
    if (!n) return missing(key), false;
    try {
      return n.as<bool>();
    } catch (const YAML::Exception&) {
      errors_.push_back(std::string(key) + " is not true/false");
      return false;
    }
  }
  void finish() const {
    if (errors_.empty()) return;
    std::ostringstream os;
    os << "invalid sim config " << path_ << ":";
    for (const auto& e : errors_) os << "\n  - " << e;
    throw ConfigError(os.str());
  }

 private:
  void missing(const char* key) { errors_.push_back(std::string("missing field '") + key + "'"); }
  std::string path_;
  std::vector<std::string> errors_;
};

}  // namespace

SimConfig loadSimConfig(const std::string& path) {
  YAML::Node root;
  try {
    root = YAML::LoadFile(path);
  } catch (const YAML::Exception& e) {
    throw ConfigError("cannot read sim config " + path + ": " + e.what());
  }
  Reader r(path);
  SimConfig c;
  c.timestep = r.number(root, "timestep", 1e-5, 0.01);
  c.integrator = r.choice(root, "integrator", {"euler", "implicit"});
  const YAML::Node contact = r.section(root, "contact");
  c.cone = r.choice(contact, "cone", {"elliptic", "pyramidal"});
  c.impratio = r.number(contact, "impratio", 1.0, 1000.0);
  c.friction = r.number(contact, "friction", 0.01, 5.0);
  c.condim = static_cast<int>(r.number(contact, "condim", 1, 6));
  if (c.condim != 1 && c.condim != 3 && c.condim != 4 && c.condim != 6) c.condim = 3;
  r.numbers(contact, "solref", c.solref, 2, 1e-4, 10.0);
  r.numbers(contact, "solimp", c.solimp, 3, 1e-4, 1.0);
  const YAML::Node robot = r.section(root, "robot");
  c.ground_clearance = r.number(robot, "ground_clearance", 0.0, 0.05);
  c.thigh_radius = r.number(robot, "thigh_radius", 0.001, 0.05);
  c.shank_radius = r.number(robot, "shank_radius", 0.001, 0.05);
  c.torque_speed_limit = r.flag(robot, "torque_speed_limit");
  const YAML::Node scene = r.section(root, "scene");
  c.obstacle_width = r.number(scene, "obstacle_width", 0.1, 20.0);
  c.aerial_thickness = r.number(scene, "aerial_thickness", 0.01, 5.0);
  c.desk_length = r.number(scene, "desk_length", 0.1, 20.0);
  r.finish();
  return c;
}

std::string defaultSimConfigPath() { return std::string(JUMP_CONFIG_DIR) + "/sim/mujoco.yaml"; }

}  // namespace jump::sim
