#include "jump_fsm/controller_config.h"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <vector>

#include "jump/config_dir.h"
#include "jump/yaml_fields.h"
#include "jump_fsm/takeoff_odometry.h"

namespace jump::fsm {
namespace {

// {kp: [3], kd: [3]} per joint type.
PdGains readGains(YamlFieldReader& r, const YAML::Node& root, const char* key, double kp_hi, double kd_hi) {
  PdGains g;
  const YAML::Node n = r.section(root, key);
  if (!n || !n.IsMap()) return g;
  const std::string kp = std::string(key) + ".kp", kd = std::string(key) + ".kd";
  g.kp = r.vec3(n, "kp", 0, kp_hi, kp.c_str());
  g.kd = r.vec3(n, "kd", 0, kd_hi, kd.c_str());
  return g;
}

// Gains are bounded by max_kp / max_kd in validateControllerConfig; the read itself only refuses absurd values.
constexpr double kBig = 1e6;

// Loop, damping, stand-up and the balance stand with its standing check.
void readStand(YamlFieldReader& r, const YAML::Node& root, ControllerConfig* cfg) {
  ControllerConfig& c = *cfg;
  c.control_rate_hz = r.scalar(root, "control_rate_hz", 100, 10000);
  c.damping_kd = r.scalar(root, "damping_kd", 0, 20);
  c.stand_up_duration = r.scalar(root, "stand_up_duration", 0.01, 60);
  c.stand_up_gains = readGains(r, root, "stand_up_gains", kBig, kBig);
  c.stand_gains = readGains(r, root, "stand_gains", kBig, kBig);
  c.stand_height_gain = r.scalar(root, "stand_height_gain", 0, 2);
  c.stand_attitude_gain = r.scalar(root, "stand_attitude_gain", 0, 1);
  c.standing_max_joint_error = r.scalar(root, "standing_max_joint_error", 0.001, 2);
  c.standing_max_joint_speed = r.scalar(root, "standing_max_joint_speed", 0.001, 50);
  c.joint_speed_filter_time_constant = r.scalar(root, "joint_speed_filter_time_constant", 0, 1);
  c.standing_max_tilt = r.scalar(root, "standing_max_tilt", 0.001, 1.5);
  c.standing_min_time = r.scalar(root, "standing_min_time", 0, 10);
}

// The jump's blend and push: stance gains, the measured-feet retarget and the trunk feedback.
void readStance(YamlFieldReader& r, const YAML::Node& root, ControllerConfig* cfg) {
  ControllerConfig& c = *cfg;
  c.blend_duration = r.scalar(root, "blend_duration", 0.001, 10);
  c.jump_stance_gains = readGains(r, root, "jump_stance_gains", kBig, kBig);
  c.stance_from_measured_feet = r.flag(root, "stance_from_measured_feet");
  c.stance_offset_release_time = r.scalar(root, "stance_offset_release_time", 0.001, 1);
  const YAML::Node feedback = r.section(root, "stance_feedback");
  StanceFeedbackGains& g = c.stance_feedback;
  g.position = r.scalar(feedback, "position_gain", 0, 2000);
  g.velocity = r.scalar(feedback, "velocity_gain", 0, 100);
  g.attitude = r.scalar(feedback, "attitude_gain", 0, 2000);
  g.rate = r.scalar(feedback, "rate_gain", 0, 100);
  g.max_foot_force = r.scalar(feedback, "max_foot_force", 0, 200);
}

// Flight: gains, tuck and untuck, the flight clock.
void readFlight(YamlFieldReader& r, const YAML::Node& root, ControllerConfig* cfg) {
  ControllerConfig& c = *cfg;
  c.flight_gains = readGains(r, root, "flight_gains", kBig, kBig);
  c.landing_gains = readGains(r, root, "landing_gains", kBig, kBig);
  c.landing_gains_scale = r.scalar(root, "landing_gains_scale", 0.01, 100);
  c.tuck_ramp_duration = r.scalar(root, "tuck_ramp_duration", 0.001, 1);
  c.tuck_front_q = r.vec3(root, "tuck_front_q", -2 * M_PI, 2 * M_PI);
  c.tuck_rear_q = r.vec3(root, "tuck_rear_q", -2 * M_PI, 2 * M_PI);
  c.untuck_lead_time = r.scalar(root, "untuck_lead_time", 0, 1);
  c.untuck_duration = r.scalar(root, "untuck_duration", 0.001, 1);
  c.flight_clock_from_leg_odometry_only = r.flag(root, "flight_clock_from_leg_odometry_only");
  c.leg_odometry_fit_window = r.scalar(root, "leg_odometry_fit_window", 0, 0.1);
}

// The landing posture and where the feet go at touchdown.
void readLandingPosture(YamlFieldReader& r, const YAML::Node& root, ControllerConfig* cfg) {
  ControllerConfig& c = *cfg;
  c.landing_front_hip_offset = r.scalar(root, "landing_front_hip_offset", -1.5, 1.5);
  c.landing_rear_hip_offset = r.scalar(root, "landing_rear_hip_offset", -1.5, 1.5);
  c.landing_knee = r.scalar(root, "landing_knee", 0, 3);
  c.landing_capture_gain = r.scalar(root, "landing_capture_gain", 0, 3);
  c.landing_capture_reach_factor = r.scalar(root, "landing_capture_reach_factor", 0.5, 3);
  c.landing_velocity_gain = r.scalar(root, "landing_velocity_gain", 0, 1);
  c.landing_max_foot_shift = r.scalar(root, "landing_max_foot_shift", 0, 0.3);
  c.landing_obstacle_clearance = r.scalar(root, "landing_obstacle_clearance", 0, 0.1);
  c.landing_max_attitude_compensation = r.scalar(root, "landing_max_attitude_compensation", 0, 1.5);
  c.landing_feet_at_stand_footprint = r.flag(root, "landing_feet_at_stand_footprint");
  c.landing_foot_extension = r.scalar(root, "landing_foot_extension", 0, 0.15);
  c.landing_body_tracking = r.flag(root, "landing_body_tracking");
  c.landing_body_settle_rate = r.scalar(root, "landing_body_settle_rate", 0.5, 100);
  c.landing_body_settle_rate_z = r.scalar(root, "landing_body_settle_rate_z", 0.5, 100);
  c.landing_rotation_settle_rate = r.scalar(root, "landing_rotation_settle_rate", 0.5, 100);
}

// task_profiles: one map per task class (every class required; rejectUnknownKeys refuses other names), each
// with every field of TaskProfile.
void readTaskProfiles(YamlFieldReader& r, const YAML::Node& root, ControllerConfig* cfg) {
  const YAML::Node profiles = r.section(root, "task_profiles");
  for (int i = 0; i < kNumTaskClasses; ++i) {
    const YAML::Node n = r.section(profiles, taskClassName(static_cast<TaskClass>(i)));
    TaskProfile& p = cfg->task_profiles[i];
    p.use_plan_flight = r.flag(n, "use_plan_flight");
    p.attitude_lead_time = r.scalar(n, "attitude_lead_time", 0, 0.2);
    p.trailing_feet_raise = r.scalar(n, "trailing_feet_raise", 0, 0.15);
    p.trailing_feet_level_gain = r.scalar(n, "trailing_feet_level_gain", 0, 1);
    p.landing_posture_from_plan = r.flag(n, "landing_posture_from_plan");
    p.flight_clock_from_measured_fall = r.flag(n, "flight_clock_from_measured_fall");
    p.untuck_from_plan = r.flag(n, "untuck_from_plan");
  }
}

// Touchdown detection, the landing's filter and stiffness ramp, the settle.
void readTouchdownAndSettle(YamlFieldReader& r, const YAML::Node& root, ControllerConfig* cfg) {
  ControllerConfig& c = *cfg;
  c.touchdown_force_threshold = r.scalar(root, "touchdown_force_threshold", 0.1, 1000);
  c.touchdown_knee_deflection = r.scalar(root, "touchdown_knee_deflection", 0.01, 2);
  c.touchdown_min_specific_force = r.scalar(root, "touchdown_min_specific_force", 0, 100);
  c.touchdown_arm_joint_speed = r.scalar(root, "touchdown_arm_joint_speed", 0.1, 100);
  c.touchdown_arm_timeout = r.scalar(root, "touchdown_arm_timeout", 0, 1);
  c.touchdown_min_flight_time = r.scalar(root, "touchdown_min_flight_time", 0, 1);
  c.touchdown_confirm_time = r.scalar(root, "touchdown_confirm_time", 0, 0.1);
  c.touchdown_late_timeout = r.scalar(root, "touchdown_late_timeout", 0, 2);
  c.landing_filter_time_constant = r.scalar(root, "landing_filter_time_constant", 1e-4, 2);
  c.landing_stiffness_ramp_time = r.scalar(root, "landing_stiffness_ramp_time", 0, 2);
  c.landing_initial_stiffness = r.scalar(root, "landing_initial_stiffness", 0, 1);
  c.landing_stand_blend_duration = r.scalar(root, "landing_stand_blend_duration", 0.001, 5);
  c.settle_duration = r.scalar(root, "settle_duration", 0, 10);
  c.settle_timeout = r.scalar(root, "settle_timeout", 0.01, 60);
}

// The library selector, command limits and the safety checks' bounds.
void readSelectorAndSafety(YamlFieldReader& r, const YAML::Node& root, ControllerConfig* cfg) {
  ControllerConfig& c = *cfg;
  c.selector_tolerance = r.scalar(root, "selector_tolerance", 0, 100);
  c.selector_accuracy_distance = r.scalar(root, "selector_accuracy_distance", 0, 1);
  c.selector_accuracy_rotation = r.scalar(root, "selector_accuracy_rotation", 0, M_PI);
  c.selector_accuracy_height = r.scalar(root, "selector_accuracy_height", 0, 1);
  c.selector_accuracy_position = r.scalar(root, "selector_accuracy_position", 0, 1);
  c.allow_uncertified = r.flag(root, "allow_uncertified");
  c.min_success_rate = r.scalar(root, "min_success_rate", 0, 1);
  c.max_command_distance = r.scalar(root, "max_command_distance", 0, 3);
  c.max_command_rotation = r.scalar(root, "max_command_rotation", 0, 4 * M_PI);
  c.max_landing_height = r.scalar(root, "max_landing_height", 0, 1);
  c.max_tilt_outside_rotation = r.scalar(root, "max_tilt_outside_rotation", 0.01, M_PI);
  c.max_rotation_error_landing = r.scalar(root, "max_rotation_error_landing", 0.01, M_PI);
  c.max_attitude_error_stance = r.scalar(root, "max_attitude_error_stance", 0.01, M_PI);
  c.joint_limit_margin = r.scalar(root, "joint_limit_margin", 0, 0.5);
  c.max_joint_speed_factor = r.scalar(root, "max_joint_speed_factor", 1, 10);
  c.max_kp = r.vec3(root, "max_kp", 1, 10000);
  c.max_kd = r.vec3(root, "max_kd", 0.01, 1000);
}

}  // namespace

std::string defaultControllerConfigPath() { return configPath("controller/controller.yaml"); }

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
  for (int j = 0; j < 3; ++j) {
    positive(c.max_kp[j], "max_kp");
    positive(c.max_kd[j], "max_kd");
  }
  if (c.control_rate_hz < 100 || c.control_rate_hz > 10000) e.push_back("control_rate_hz must be in [100, 10000]");
  if (c.untuck_lead_time < 0) e.push_back("untuck_lead_time must be >= 0");
  if (c.settle_timeout <= c.settle_duration) e.push_back("settle_timeout must exceed settle_duration");
  if (c.untuck_duration > c.untuck_lead_time + 1e-12 && c.untuck_lead_time > 0)
    e.push_back("untuck_duration must not exceed untuck_lead_time (the legs must be out before touchdown)");
  if (c.leg_odometry_fit_window * c.control_rate_hz > TakeoffOdometry::kCapacity - 1)
    e.push_back("leg_odometry_fit_window * control_rate_hz exceeds the odometry's " +
                std::to_string(TakeoffOdometry::kCapacity - 1) + " samples");
  const PdGains* all[] = {&c.stand_up_gains, &c.stand_gains, &c.jump_stance_gains, &c.flight_gains, &c.landing_gains};
  const char* names[] = {"stand_up_gains", "stand_gains", "jump_stance_gains", "flight_gains", "landing_gains"};
  const char* joints[] = {"ab/ad", "hip", "knee"};
  auto within = [&](double v, double max, const std::string& what, int j, const char* limit) {
    if (!(v >= 0) || v > max) {
      e.push_back(what + " " + joints[j] + " " + std::to_string(v) + " outside [0, " + limit + " " +
                  std::to_string(max) + "]");
    }
  };
  for (int i = 0; i < 5; ++i) {
    for (int j = 0; j < 3; ++j) {
      within(all[i]->kp[j], c.max_kp[j], std::string(names[i]) + ".kp", j, "max_kp");
      within(all[i]->kd[j], c.max_kd[j], std::string(names[i]) + ".kd", j, "max_kd");
    }
  }
  for (int j = 0; j < 3; ++j) {
    within(c.landing_gains.kp[j] * c.landing_gains_scale, c.max_kp[j], "landing_gains.kp * scale", j, "max_kp");
    within(c.landing_gains.kd[j] * c.landing_gains_scale, c.max_kd[j], "landing_gains.kd * scale", j, "max_kd");
  }
  if (!(c.min_success_rate >= 0 && c.min_success_rate <= 1)) e.push_back("min_success_rate must be in [0, 1]");
  const double accuracy[] = {c.selector_accuracy_distance, c.selector_accuracy_rotation, c.selector_accuracy_height,
                             c.selector_accuracy_position};
  for (double a : accuracy)
    if (!(a >= 0)) e.push_back("selector_accuracy_* must be >= 0");
  for (int i = 0; i < kNumTaskClasses; ++i) {
    const TaskProfile& p = c.task_profiles[i];
    // The held touchdown joints continue the plan's swing; after the configured tuck they would be a jump.
    if (p.untuck_from_plan && !p.use_plan_flight)
      e.push_back(std::string("task_profiles.") + taskClassName(static_cast<TaskClass>(i)) +
                  ": untuck_from_plan needs use_plan_flight");
  }
  if (!(c.damping_kd >= 0) || c.damping_kd > c.max_kd.minCoeff()) e.push_back("damping_kd outside [0, min(max_kd)]");
  std::string out;
  for (const auto& s : e) out += (out.empty() ? "" : "; ") + s;
  return out;
}

ControllerConfig loadControllerConfig(const std::string& path) {
  const YAML::Node root = loadYamlFile("controller config", path);
  YamlFieldReader r("controller config", path);
  ControllerConfig c;
  readStand(r, root, &c);
  readStance(r, root, &c);
  readFlight(r, root, &c);
  readLandingPosture(r, root, &c);
  readTaskProfiles(r, root, &c);
  readTouchdownAndSettle(r, root, &c);
  readSelectorAndSafety(r, root, &c);
  r.rejectUnknownKeys();
  if (r.ok()) {
    const std::string v = validateControllerConfig(c);
    if (!v.empty()) r.error(v);
  }
  r.finish();
  return c;
}

}  // namespace jump::fsm
