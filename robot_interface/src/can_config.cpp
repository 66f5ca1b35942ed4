#include "jump_can/can_config.h"

#include <set>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "jump/yaml_fields.h"

namespace jump {
namespace can {
namespace {

const char* kJointKeys[kJointsPerLeg] = {"abad", "hip", "knee"};

// CAN ids are 11 bits; the reply names its motor in one byte (docs/can-wiring.md).
constexpr long long kMaxCanId = 0x7FF;

Range readRange(YamlFieldReader& r, const YAML::Node& node, const char* key) {
  const auto v = r.pair(node, key, -1e9, 1e9, YamlFieldReader::PairOrder::kBelow);
  return Range{v[0], v[1]};
}

// motor_models: value ranges per firmware build, by model name.
void readMotorModels(YamlFieldReader& r, const YAML::Node& root, CanConfig* c) {
  const YAML::Node models = r.section(root, "motor_models");
  const std::vector<std::string> names = r.keys(models);
  r.require(!models.IsDefined() || !models.IsMap() || !names.empty(), "motor_models: missing or empty");
  for (const std::string& name : names) {
    const YAML::Node m = r.section(models, name.c_str());
    MotorRanges ranges;
    ranges.position = readRange(r, m, "position");
    ranges.velocity = readRange(r, m, "velocity");
    ranges.kp = readRange(r, m, "kp");
    ranges.kd = readRange(r, m, "kd");
    ranges.torque = readRange(r, m, "torque");
    if (ranges.kp.min < 0 || ranges.kd.min < 0)
      r.error(r.name(models, name.c_str()) + ".kp/kd: gains cannot be negative");
    c->motor_models[name] = ranges;
  }
}

// buses: one per leg. Returns the interfaces in use.
std::set<std::string> readBuses(YamlFieldReader& r, const YAML::Node& root, CanConfig* c) {
  const YAML::Node buses = r.section(root, "buses");
  std::set<std::string> used;
  for (int leg = 0; leg < kNumLegs; ++leg) {
    if (!r.has(buses, legName(leg))) {
      r.text(buses, legName(leg));  // reports it missing
      continue;
    }
    std::string& name = c->bus_interfaces[leg];
    name = r.text(buses, legName(leg));
    const std::string where = r.name(buses, legName(leg));
    if (name.empty() || name.size() > 15) r.error(where + ": interface name must be 1..15 characters");
    if (!used.insert(name).second) r.error(where + ": interface " + name + " used by two legs");
  }
  return used;
}

// motors: one entry per joint type, the same on every leg.
void readMotors(YamlFieldReader& r, const YAML::Node& root, CanConfig* c) {
  const YAML::Node motors = r.section(root, "motors");
  std::set<uint32_t> ids;
  for (int j = 0; j < kJointsPerLeg; ++j) {
    const YAML::Node m = r.section(motors, kJointKeys[j]);
    if (!m.IsDefined() || !m.IsMap()) continue;
    const std::string where = r.name(motors, kJointKeys[j]) + ".";
    const auto id = static_cast<uint32_t>(r.integer(m, "id", 0, 0xFFFFFFFFLL));
    const std::string model = r.text(m, "model");
    const double ratio = r.scalar(m, "ratio", 1e-6, 1e6);
    // The reply names its motor in one byte: an id above 0xFF could never be matched.
    if (id == 0 || id == c->master_id || id > 0xFFu)
      r.error(where + "id: must be 1..255 (the reply's byte 0) and not master_id");
    if (!ids.insert(id).second) r.error(where + "id: " + std::to_string(id) + " used twice on a bus");
    const auto model_it = c->motor_models.find(model);
    if (!model.empty() && model_it == c->motor_models.end())
      r.error(where + "model: unknown motor model '" + model + "'");
    for (int leg = 0; leg < kNumLegs; ++leg) {
      MotorSlot& s = c->motors[jointIndex(leg, j)];
      s.leg = leg;
      s.joint = j;
      s.bus = leg;
      s.motor_id = id;
      s.model = model;
      if (model_it != c->motor_models.end()) s.ranges = model_it->second;
      s.map.ratio = ratio;
    }
  }
}

// joint_sign, joint_offset: [abad, hip, knee] per leg.
void readJointMaps(YamlFieldReader& r, const YAML::Node& root, CanConfig* c) {
  const YAML::Node signs = r.section(root, "joint_sign");
  const YAML::Node offsets = r.section(root, "joint_offset");
  for (int leg = 0; leg < kNumLegs; ++leg) {
    double sign[3] = {1, 1, 1}, offset[3] = {0, 0, 0};
    r.numbers(signs, legName(leg), sign, 3, -1, 1);
    r.numbers(offsets, legName(leg), offset, 3, -1e3, 1e3);
    for (int j = 0; j < 3; ++j) {
      if (sign[j] != 1.0 && sign[j] != -1.0) r.error(r.name(signs, legName(leg)) + ": each sign must be +1 or -1");
      c->motors[jointIndex(leg, j)].map.sign = sign[j];
      c->motors[jointIndex(leg, j)].map.offset = offset[j];
    }
  }
}

void readTiming(YamlFieldReader& r, const YAML::Node& root, CanTiming* t) {
  const YAML::Node n = r.section(root, "timing");
  t->control_period_s = r.scalar(n, "control_period_s", 1e-6, 10);
  t->reply_deadline_s = r.scalar(n, "reply_deadline_s", 1e-7, 10);
  t->special_frame_timeout_s = r.scalar(n, "special_frame_timeout_s", 1e-6, 60);
  t->special_frame_attempts = static_cast<int>(r.integer(n, "special_frame_attempts", 1, 1000, 1));
  t->missed_ticks_to_fault = static_cast<int>(r.integer(n, "missed_ticks_to_fault", 1, 1000000, 1));
  t->realtime = r.flag(n, "realtime");
}

// imu: the IMU side channel; its other fields are read only when it is enabled.
void readImu(YamlFieldReader& r, const YAML::Node& root, const std::set<std::string>& buses, ImuChannel* imu) {
  const YAML::Node n = r.section(root, "imu");
  imu->enabled = r.flag(n, "enabled");
  if (!imu->enabled) {
    for (const char* key : {"interface", "base_id", "missed_ticks_to_fault", "synchronous"}) r.has(n, key);
    return;
  }
  imu->interface = r.text(n, "interface");
  imu->base_id = static_cast<uint32_t>(r.integer(n, "base_id", 0, kMaxCanId - 4, 0));
  imu->missed_ticks_to_fault = static_cast<int>(r.integer(n, "missed_ticks_to_fault", 1, 1000000, 1));
  imu->synchronous = r.flag(n, "synchronous");
  if (imu->base_id % 8 != 0) r.error("imu.base_id: must be a multiple of 8 (one kernel filter covers its 5 ids)");
  if (buses.count(imu->interface))
    r.error("imu.interface: " + imu->interface + " is a motor bus; the IMU channel has its own");
}

void readReplyChecks(YamlFieldReader& r, const YAML::Node& root, ReplyChecks* checks) {
  const YAML::Node n = r.section(root, "reply_checks");
  checks->position_margin_rad = r.scalar(n, "position_margin_rad", 0, 100);
  checks->velocity_limit_factor = r.scalar(n, "velocity_limit_factor", 1e-6, 1000);
}

}  // namespace

CanConfig loadCanConfig(const std::string& path) {
  const YAML::Node root = loadYamlFile("robot-interface config", path);
  YamlFieldReader r("robot-interface config", path);
  CanConfig c;
  c.bitrate = static_cast<int>(r.integer(root, "bitrate", 1, 100000000, 1));
  c.master_id = static_cast<uint32_t>(r.integer(root, "master_id", 0, kMaxCanId, 0));
  readMotorModels(r, root, &c);
  const std::set<std::string> buses = readBuses(r, root, &c);
  readMotors(r, root, &c);
  readJointMaps(r, root, &c);
  readTiming(r, root, &c.timing);
  readImu(r, root, buses, &c.imu);
  readReplyChecks(r, root, &c.reply_checks);
  c.zero_on_enable = r.flag(root, "zero_on_enable");
  r.rejectUnknownKeys();
  r.finish();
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
