#include "jump_fsm/controller_config.h"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <set>
#include <sstream>
#include <vector>

namespace jump::fsm {
namespace {

// Collects every problem of a YAML file; the caller fails once with the whole list.
class Reader {
 public:
  Reader(const YAML::Node& root, std::vector<std::string>* errors) : root_(root), errors_(errors) {}

  double scalar(const char* key, double lo, double hi) {
    seen_.insert(key);
    const YAML::Node n = root_[key];
    if (!n) return missing(key), 0.0;
    try {
      const double v = n.as<double>();
      if (!std::isfinite(v) || v < lo || v > hi) outside(key, v, lo, hi);
      return v;
    } catch (const YAML::Exception&) {
      errors_->push_back(std::string(key) + " is not a number");
      return 0.0;
    }
  }
  bool flag(const char* key) {
    seen_.insert(key);
    const YAML::Node n = root_[key];
    if (!n) return missing(key), false;
    try {
      return n.as<bool>();
    } catch (const YAML::Exception&) {
      errors_->push_back(std::string(key) + " must be true or false");
      return false;
    }
  }
  Vec3 vec3(const char* key, double lo, double hi) {
    seen_.insert(key);
    return vec3Of(root_[key], key, lo, hi);
  }
  PdGains gains(const char* key, double kp_hi, double kd_hi) {
    seen_.insert(key);
    const YAML::Node n = root_[key];
    PdGains g;
    if (!n) return missing(key), g;
    if (!n.IsMap()) {
      errors_->push_back(std::string(key) + " must be a map {kp: [3], kd: [3]}");
      return g;
    }
    g.kp = vec3Of(n["kp"], (std::string(key) + ".kp").c_str(), 0, kp_hi);
    g.kd = vec3Of(n["kd"], (std::string(key) + ".kd").c_str(), 0, kd_hi);
    return g;
  }
  // Keys in the file that no field reads: almost always a typo.
  void unknownKeys() {
    if (!root_.IsMap()) return;
    for (const auto& kv : root_) {
      const std::string k = kv.first.as<std::string>();
      if (!seen_.count(k)) errors_->push_back("unknown key " + k);
    }
  }

 private:
  Vec3 vec3Of(const YAML::Node& n, const std::string& key, double lo, double hi) {
    if (!n) return missing(key), Vec3::Zero();
    if (!n.IsSequence() || n.size() != 3) {
      errors_->push_back(key + " must be a list of 3 numbers");
      return Vec3::Zero();
    }
    Vec3 v = Vec3::Zero();
    for (int i = 0; i < 3; ++i) {
      try {
        v[i] = n[i].as<double>();
      } catch (const YAML::Exception&) {
        errors_->push_back(key + "[" + std::to_string(i) + "] is not a number");
        continue;
      }
      if (!std::isfinite(v[i]) || v[i] < lo || v[i] > hi) outside(key + "[" + std::to_string(i) + "]", v[i], lo, hi);
    }
    return v;
  }
  void missing(const std::string& key) { errors_->push_back("missing " + key); }
  void outside(const std::string& key, double v, double lo, double hi) {
    std::ostringstream os;
    os << key << " = " << v << " outside [" << lo << ", " << hi << "]";
    errors_->push_back(os.str());
  }
  YAML::Node root_;
  std::vector<std::string>* errors_;
  std::set<std::string> seen_;
};

}  // namespace

std::string defaultControllerConfigPath() { return std::string(JUMP_CONFIG_DIR) + "/controller/controller.yaml"; }

std::string validateControllerConfig(const ControllerConfig& c) {
  std::vector<std::string> e;
  auto positive = [&](double v, const char* name) {
    if (!(std::isfinite(v) && v > 0)) e.push_back(std::string(name) + " must be > 0");
  };
  positive(c.control_rate_hz, "control_rate_hz");
  positive(c.stand_up_duration, "stand_up_duration");
  positive(c.blend_duration, "blend_duration");
  positive(c.tuck_ramp_duration, "tuck_ramp_duration");
  positive(c.untuck_duration, "untuck_duration");
  positive(c.landing_filter_time_constant, "landing_filter_time_constant");
  positive(c.landing_stand_blend_duration, "landing_stand_blend_duration");
  positive(c.touchdown_force_threshold, "touchdown_force_threshold");
  positive(c.max_kp, "max_kp");
  positive(c.max_kd, "max_kd");
  if (c.control_rate_hz < 100 || c.control_rate_hz > 10000) e.push_back("control_rate_hz must be in [100, 10000]");
  if (c.untuck_lead_time < 0) e.push_back("untuck_lead_time must be >= 0");
  if (c.settle_timeout <= c.settle_duration) e.push_back("settle_timeout must exceed settle_duration");
  if (c.untuck_duration > c.untuck_lead_time + 1e-12 && c.untuck_lead_time > 0)
    e.push_back("untuck_duration must not exceed untuck_lead_time (the legs must be out before touchdown)");
  const PdGains* all[] = {&c.stand_up_gains, &c.stand_gains, &c.jump_stance_gains, &c.flight_gains, &c.landing_gains};
  const char* names[] = {"stand_up_gains", "stand_gains", "jump_stance_gains", "flight_gains", "landing_gains"};
  for (int i = 0; i < 5; ++i) {
    for (int j = 0; j < 3; ++j) {
      if (!(all[i]->kp[j] >= 0) || all[i]->kp[j] > c.max_kp) e.push_back(std::string(names[i]) + ".kp outside [0, max_kp]");
      if (!(all[i]->kd[j] >= 0) || all[i]->kd[j] > c.max_kd) e.push_back(std::string(names[i]) + ".kd outside [0, max_kd]");
    }
  }
  for (int j = 0; j < 3; ++j) {
    if (c.landing_gains.kp[j] * c.landing_gains_scale > c.max_kp) e.push_back("landing_gains.kp * scale exceeds max_kp");
    if (c.landing_gains.kd[j] * c.landing_gains_scale > c.max_kd) e.push_back("landing_gains.kd * scale exceeds max_kd");
  }
  std::string out;
  for (const auto& s : e) out += (out.empty() ? "" : "; ") + s;
  return out;
}

ControllerConfig loadControllerConfig(const std::string& path) {
  YAML::Node root;
  try {
    root = YAML::LoadFile(path);
  } catch (const YAML::Exception& ex) {
    throw ConfigError("cannot read controller config " + path + ": " + ex.what());
  }
  std::vector<std::string> errors;
  Reader r(root, &errors);
  ControllerConfig c;
  constexpr double kBig = 1e6;
  c.control_rate_hz = r.scalar("control_rate_hz", 100, 10000);
  c.damping_kd = r.scalar("damping_kd", 0, 20);
  c.stand_up_duration = r.scalar("stand_up_duration", 0.01, 60);
  c.stand_up_gains = r.gains("stand_up_gains", kBig, kBig);
  c.stand_gains = r.gains("stand_gains", kBig, kBig);
  c.stand_height_gain = r.scalar("stand_height_gain", 0, 2);
  c.stand_attitude_gain = r.scalar("stand_attitude_gain", 0, 1);
  c.standing_max_joint_error = r.scalar("standing_max_joint_error", 0.001, 2);
  c.standing_max_joint_speed = r.scalar("standing_max_joint_speed", 0.001, 50);
  c.standing_max_tilt = r.scalar("standing_max_tilt", 0.001, 1.5);
  c.standing_min_time = r.scalar("standing_min_time", 0, 10);
  c.blend_duration = r.scalar("blend_duration", 0.001, 10);
  c.jump_stance_gains = r.gains("jump_stance_gains", kBig, kBig);
  c.flight_gains = r.gains("flight_gains", kBig, kBig);
  c.landing_gains = r.gains("landing_gains", kBig, kBig);
  c.landing_gains_scale = r.scalar("landing_gains_scale", 0.01, 100);
  c.use_plan_flight_for_jumps = r.flag("use_plan_flight_for_jumps");
  c.use_plan_flight_for_flips = r.flag("use_plan_flight_for_flips");
  c.tuck_ramp_duration = r.scalar("tuck_ramp_duration", 0.001, 1);
  c.tuck_front_q = r.vec3("tuck_front_q", -2 * M_PI, 2 * M_PI);
  c.tuck_rear_q = r.vec3("tuck_rear_q", -2 * M_PI, 2 * M_PI);
  c.untuck_lead_time = r.scalar("untuck_lead_time", 0, 1);
  c.untuck_duration = r.scalar("untuck_duration", 0.001, 1);
  c.landing_front_hip_offset = r.scalar("landing_front_hip_offset", -1.5, 1.5);
  c.landing_rear_hip_offset = r.scalar("landing_rear_hip_offset", -1.5, 1.5);
  c.landing_knee = r.scalar("landing_knee", 0, 3);
  c.landing_posture_from_plan_for_jumps = r.flag("landing_posture_from_plan_for_jumps");
  c.landing_posture_from_plan_for_flips = r.flag("landing_posture_from_plan_for_flips");
  c.landing_capture_gain = r.scalar("landing_capture_gain", 0, 3);
  c.landing_capture_reach_factor = r.scalar("landing_capture_reach_factor", 0.5, 3);
  c.landing_velocity_gain = r.scalar("landing_velocity_gain", 0, 1);
  c.landing_max_foot_shift = r.scalar("landing_max_foot_shift", 0, 0.3);
  c.landing_max_attitude_compensation = r.scalar("landing_max_attitude_compensation", 0, 1.5);
  c.landing_feet_at_stand_footprint = r.flag("landing_feet_at_stand_footprint");
  c.landing_foot_extension = r.scalar("landing_foot_extension", 0, 0.15);
  c.landing_attitude_lead_time_flips = r.scalar("landing_attitude_lead_time_flips", 0, 0.2);
  c.landing_body_tracking = r.flag("landing_body_tracking");
  c.landing_body_settle_rate = r.scalar("landing_body_settle_rate", 0.5, 100);
  c.landing_body_settle_rate_z = r.scalar("landing_body_settle_rate_z", 0.5, 100);
  c.landing_rotation_settle_rate = r.scalar("landing_rotation_settle_rate", 0.5, 100);
  c.touchdown_force_threshold = r.scalar("touchdown_force_threshold", 0.1, 1000);
  c.touchdown_knee_deflection = r.scalar("touchdown_knee_deflection", 0.01, 2);
  c.touchdown_min_specific_force = r.scalar("touchdown_min_specific_force", 0, 100);
  c.touchdown_arm_joint_speed = r.scalar("touchdown_arm_joint_speed", 0.1, 100);
  c.touchdown_arm_timeout = r.scalar("touchdown_arm_timeout", 0, 1);
  c.touchdown_min_flight_time = r.scalar("touchdown_min_flight_time", 0, 1);
  c.touchdown_confirm_time = r.scalar("touchdown_confirm_time", 0, 0.1);
  c.touchdown_late_timeout = r.scalar("touchdown_late_timeout", 0, 2);
  c.landing_filter_time_constant = r.scalar("landing_filter_time_constant", 1e-4, 2);
  c.landing_stiffness_ramp_time = r.scalar("landing_stiffness_ramp_time", 0, 2);
  c.landing_initial_stiffness = r.scalar("landing_initial_stiffness", 0, 1);
  c.landing_stand_blend_duration = r.scalar("landing_stand_blend_duration", 0.001, 5);
  c.settle_duration = r.scalar("settle_duration", 0, 10);
  c.settle_timeout = r.scalar("settle_timeout", 0.01, 60);
  c.selector_tolerance = r.scalar("selector_tolerance", 0, 100);
  c.allow_uncertified = r.flag("allow_uncertified");
  c.max_command_distance = r.scalar("max_command_distance", 0, 3);
  c.max_command_rotation = r.scalar("max_command_rotation", 0, 4 * M_PI);
  c.max_landing_height = r.scalar("max_landing_height", 0, 1);
  c.max_tilt_outside_rotation = r.scalar("max_tilt_outside_rotation", 0.01, M_PI);
  c.max_rotation_error_landing = r.scalar("max_rotation_error_landing", 0.01, M_PI);
  c.max_attitude_error_stance = r.scalar("max_attitude_error_stance", 0.01, M_PI);
  c.joint_limit_margin = r.scalar("joint_limit_margin", 0, 0.5);
  c.max_joint_speed_factor = r.scalar("max_joint_speed_factor", 1, 10);
  c.max_kp = r.scalar("max_kp", 1, 10000);
  c.max_kd = r.scalar("max_kd", 0.01, 1000);
  r.unknownKeys();
  if (errors.empty()) {
    const std::string v = validateControllerConfig(c);
    if (!v.empty()) errors.push_back(v);
  }
  if (!errors.empty()) {
    std::string msg = "invalid controller config " + path + ":";
    for (const auto& e : errors) msg += "\n  - " + e;
    throw ConfigError(msg);
  }
  return c;
}

}  // namespace jump::fsm
