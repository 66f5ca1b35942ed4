#include "jump_can/can_config.h"

#include <set>
#include <sstream>
#include <vector>

#include <yaml-cpp/yaml.h>

namespace jump {
namespace can {
namespace {

class Problems {
 public:
  void add(const std::string& p) { list_.push_back(p); }
  bool empty() const { return list_.empty(); }
  std::string text(const std::string& path) const {
    std::ostringstream s;
    s << "robot-interface config " << path << ": " << list_.size() << " problem(s):";
    for (const std::string& p : list_) s << "\n  - " << p;
    return s.str();
  }
 private:
  std::vector<std::string> list_;
};

template <typename T>
bool get(const YAML::Node& node, const std::string& key, const std::string& where, T* out, Problems* problems) {
  if (!node || !node.IsMap() || !node[key]) {
    problems->add(where + key + ": missing");
    return false;
  }
  try {
    *out = node[key].as<T>();
    return true;
  } catch (const YAML::Exception& e) {
    problems->add(where + key + ": not a valid value (" + e.msg + ")");
    return false;
  }
}

Range getRange(const YAML::Node& node, const std::string& key, const std::string& where, Problems* problems) {
  std::vector<double> v;
  Range r;
  if (!get(node, key, where, &v, problems)) return r;
  if (v.size() != 2) {
    problems->add(where + key + ": needs [min, max], got " + std::to_string(v.size()) + " values");
    return r;
  }
  r = Range{v[0], v[1]};
  if (!(r.min < r.max)) problems->add(where + key + ": min must be below max");
  return r;
}

const char* kJointKeys[kJointsPerLeg] = {"abad", "hip", "knee"};

}  // namespace

CanConfig loadCanConfig(const std::string& path) {
  YAML::Node root;
  try {
    root = YAML::LoadFile(path);
  } catch (const YAML::Exception& e) {
    throw ConfigError("robot-interface config " + path + ": cannot read: " + e.msg);
  }
  Problems problems;
  CanConfig c;
  get(root, "bitrate", "", &c.bitrate, &problems);
  if (c.bitrate <= 0) problems.add("bitrate: must be positive");
  get(root, "master_id", "", &c.master_id, &problems);
  if (c.master_id > 0x7FFu) problems.add("master_id: must be an 11-bit id");

  // Motor models: value ranges per firmware build.
  const YAML::Node models = root["motor_models"];
  if (!models || !models.IsMap() || models.size() == 0) {
    problems.add("motor_models: missing or empty");
  } else {
    for (const auto& kv : models) {
      const std::string name = kv.first.as<std::string>();
      const std::string where = "motor_models." + name + ".";
      MotorRanges r;
      r.position = getRange(kv.second, "position", where, &problems);
      r.velocity = getRange(kv.second, "velocity", where, &problems);
      r.kp = getRange(kv.second, "kp", where, &problems);
      r.kd = getRange(kv.second, "kd", where, &problems);
      r.torque = getRange(kv.second, "torque", where, &problems);
      if (r.kp.min < 0 || r.kd.min < 0) problems.add(where + "kp/kd: gains cannot be negative");
      c.motor_models[name] = r;
    }
  }

  // Buses: one per leg.
  const YAML::Node buses = root["buses"];
  std::set<std::string> seen_interfaces;
  for (int leg = 0; leg < kNumLegs; ++leg) {
    if (get(buses, legName(leg), "buses.", &c.bus_interfaces[leg], &problems)) {
      if (c.bus_interfaces[leg].empty() || c.bus_interfaces[leg].size() > 15) {
        problems.add(std::string("buses.") + legName(leg) + ": interface name must be 1..15 characters");
      }
      if (!seen_interfaces.insert(c.bus_interfaces[leg]).second) {
        problems.add(std::string("buses.") + legName(leg) + ": interface " + c.bus_interfaces[leg] +
                     " used by two legs");
      }
    }
  }

  // Motors per joint type, signs and offsets per leg.
  const YAML::Node motors = root["motors"];
  const YAML::Node signs = root["joint_sign"];
  const YAML::Node offsets = root["joint_offset"];
  std::set<uint32_t> ids;
  for (int j = 0; j < kJointsPerLeg; ++j) {
    const std::string where = std::string("motors.") + kJointKeys[j] + ".";
    uint32_t id = 0;
    std::string model;
    double ratio = 0;
    const YAML::Node m = motors ? motors[kJointKeys[j]] : YAML::Node();
    if (!m) {
      problems.add(std::string("motors.") + kJointKeys[j] + ": missing");
      continue;
    }
    get(m, "id", where, &id, &problems);
    get(m, "model", where, &model, &problems);
    get(m, "ratio", where, &ratio, &problems);
    // The reply names its motor in one byte (docs/can-wiring.md): an id above 0xFF could never be matched.
    if (id == 0 || id == c.master_id || id > 0xFFu) {
      problems.add(where + "id: must be 1..255 (the reply's byte 0) and not master_id");
    }
    if (!ids.insert(id).second) problems.add(where + "id: " + std::to_string(id) + " used twice on a bus");
    if (!(ratio > 0)) problems.add(where + "ratio: must be positive");
    const auto model_it = c.motor_models.find(model);
    if (!model.empty() && model_it == c.motor_models.end()) {
      problems.add(where + "model: unknown motor model '" + model + "'");
    }
    for (int leg = 0; leg < kNumLegs; ++leg) {
      MotorSlot& s = c.motors[leg * kJointsPerLeg + j];
      s.leg = leg;
      s.joint = j;
      s.bus = leg;
      s.motor_id = id;
      s.model = model;
      if (model_it != c.motor_models.end()) s.ranges = model_it->second;
      s.map.ratio = ratio;
    }
  }
  for (int leg = 0; leg < kNumLegs; ++leg) {
    std::vector<double> sign, offset;
    if (get(signs, legName(leg), "joint_sign.", &sign, &problems)) {
      if (sign.size() != 3) {
        problems.add(std::string("joint_sign.") + legName(leg) + ": needs 3 values [abad, hip, knee]");
      } else {
        for (int j = 0; j < 3; ++j) {
          if (sign[j] != 1.0 && sign[j] != -1.0) {
            problems.add(std::string("joint_sign.") + legName(leg) + ": each sign must be +1 or -1");
          }
          c.motors[leg * 3 + j].map.sign = sign[j];
        }
      }
    }
    if (get(offsets, legName(leg), "joint_offset.", &offset, &problems)) {
      if (offset.size() != 3) {
        problems.add(std::string("joint_offset.") + legName(leg) + ": needs 3 values [abad, hip, knee]");
      } else {
        for (int j = 0; j < 3; ++j) c.motors[leg * 3 + j].map.offset = offset[j];
      }
    }
  }

  // Timing.
  const YAML::Node t = root["timing"];
  get(t, "control_period_s", "timing.", &c.timing.control_period_s, &problems);
  get(t, "reply_deadline_s", "timing.", &c.timing.reply_deadline_s, &problems);
  get(t, "special_frame_timeout_s", "timing.", &c.timing.special_frame_timeout_s, &problems);
  get(t, "special_frame_attempts", "timing.", &c.timing.special_frame_attempts, &problems);
  get(t, "missed_ticks_to_fault", "timing.", &c.timing.missed_ticks_to_fault, &problems);
  get(t, "realtime", "timing.", &c.timing.realtime, &problems);
  if (!(c.timing.control_period_s > 0)) problems.add("timing.control_period_s: must be positive");
  if (!(c.timing.reply_deadline_s > 0)) problems.add("timing.reply_deadline_s: must be positive");
  if (!(c.timing.special_frame_timeout_s > 0)) problems.add("timing.special_frame_timeout_s: must be positive");
  if (c.timing.special_frame_attempts < 1) problems.add("timing.special_frame_attempts: at least 1");
  if (c.timing.missed_ticks_to_fault < 1) problems.add("timing.missed_ticks_to_fault: at least 1");

  // IMU side channel.
  const YAML::Node imu = root["imu"];
  get(imu, "enabled", "imu.", &c.imu.enabled, &problems);
  if (c.imu.enabled) {
    get(imu, "interface", "imu.", &c.imu.interface, &problems);
    get(imu, "base_id", "imu.", &c.imu.base_id, &problems);
    get(imu, "missed_ticks_to_fault", "imu.", &c.imu.missed_ticks_to_fault, &problems);
    get(imu, "synchronous", "imu.", &c.imu.synchronous, &problems);
    if (c.imu.base_id + 4 > 0x7FFu) problems.add("imu.base_id: base_id + 4 must be an 11-bit id");
    if (c.imu.base_id % 8 != 0) problems.add("imu.base_id: must be a multiple of 8 (one kernel filter covers its 5 ids)");
    if (c.imu.missed_ticks_to_fault < 1) problems.add("imu.missed_ticks_to_fault: at least 1");
    if (seen_interfaces.count(c.imu.interface)) {
      problems.add("imu.interface: " + c.imu.interface + " is a motor bus; the IMU channel has its own");
    }
  }

  const YAML::Node checks = root["reply_checks"];
  get(checks, "position_margin_rad", "reply_checks.", &c.reply_checks.position_margin_rad, &problems);
  get(checks, "velocity_limit_factor", "reply_checks.", &c.reply_checks.velocity_limit_factor, &problems);
  if (c.reply_checks.position_margin_rad < 0) problems.add("reply_checks.position_margin_rad: cannot be negative");
  if (!(c.reply_checks.velocity_limit_factor > 0)) problems.add("reply_checks.velocity_limit_factor: must be positive");
  get(root, "zero_on_enable", "", &c.zero_on_enable, &problems);

  if (!problems.empty()) throw ConfigError(problems.text(path));
  return c;
}

void renameInterfaces(CanConfig* config, const std::string& from, const std::string& to) {
  auto rename = [&](std::string* name) {
    if (name->compare(0, from.size(), from) == 0) *name = to + name->substr(from.size());
  };
  for (std::string& b : config->bus_interfaces) rename(&b);
  rename(&config->imu.interface);
}

std::vector<std::string> gainLimitProblems(const CanConfig& config, const Vec3& max_kp_joint, const Vec3& max_kd_joint) {
  static const char* kJointNames[] = {"abad", "hip", "knee"};
  std::vector<std::string> problems;
  for (const MotorSlot& m : config.motors) {
    const double kp = m.map.motorStiffness(max_kp_joint[m.joint]);
    const double kd = m.map.motorStiffness(max_kd_joint[m.joint]);  // kd maps like kp: / ratio^2
    const std::string where = std::string(legName(m.leg)) + " " + kJointNames[m.joint] + " (" + m.model + ", ratio " +
                              std::to_string(m.map.ratio) + "): ";
    if (kp > m.ranges.kp.max + 1e-9) {
      problems.push_back(where + "max_kp " + std::to_string(max_kp_joint[m.joint]) + " Nm/rad is " + std::to_string(kp) +
                         " at the motor, above its KP_MAX " + std::to_string(m.ranges.kp.max));
    }
    if (kd > m.ranges.kd.max + 1e-9) {
      problems.push_back(where + "max_kd " + std::to_string(max_kd_joint[m.joint]) + " Nm s/rad is " +
                         std::to_string(kd) + " at the motor, above its KD_MAX " + std::to_string(m.ranges.kd.max));
    }
  }
  return problems;
}

}  // namespace can
}  // namespace jump
