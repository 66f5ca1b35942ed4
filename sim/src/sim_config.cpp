#include "jump_sim/sim_config.h"

#include <yaml-cpp/yaml.h>

#include <cstdio>

#include "jump/config_dir.h"
#include "jump/yaml_fields.h"

namespace jump::sim {
namespace {

// Optional section `randomization`: the shipped ranges without it.
void readRandomization(YamlFieldReader& r, const YAML::Node& root, RandomizationRanges* out) {
  if (!root["randomization"]) return;
  const YAML::Node n = r.section(root, "randomization");
  r.numbers(n, "friction", out->friction, 2, 0.01, 5.0);
  out->trunk_mass_fraction = r.scalar(n, "trunk_mass_fraction", 0.0, 0.5);
  out->com_offset = r.scalar(n, "com_offset", 0.0, 0.05);
  out->torque_constant_fraction = r.scalar(n, "torque_constant_fraction", 0.0, 0.5);
  r.numbers(n, "command_latency", out->command_latency, 2, 0.0, kMaxCommandLatency);
  out->landing_height = r.scalar(n, "landing_height", 0.0, 0.05);
  out->stance_offset = r.scalar(n, "stance_offset", 0.0, 0.03);
  r.require(out->friction[0] <= out->friction[1], "randomization.friction must be [lo, hi] with lo <= hi");
  r.require(out->command_latency[0] <= out->command_latency[1],
            "randomization.command_latency must be [lo, hi] with lo <= hi");
}

}  // namespace

SimConfig loadSimConfig(const std::string& path) {
  const YAML::Node root = loadYamlFile("sim config", path);
  YamlFieldReader r("sim config", path);
  SimConfig c;
  c.timestep = r.scalar(root, "timestep", 1e-5, 0.01);
  c.integrator = r.choice(root, "integrator", {"euler", "implicit"});
  const YAML::Node contact = r.section(root, "contact");
  c.cone = r.choice(contact, "cone", {"elliptic", "pyramidal"});
  c.impratio = r.scalar(contact, "impratio", 1.0, 1000.0);
  c.friction = r.scalar(contact, "friction", 0.01, 5.0);
  c.condim = static_cast<int>(r.integer(contact, "condim", 1, 6, c.condim));
  r.require(c.condim == 1 || c.condim == 3 || c.condim == 4 || c.condim == 6, "contact.condim must be 1, 3, 4 or 6");
  r.numbers(contact, "solref", c.solref, 2, 1e-4, 10.0);
  r.numbers(contact, "solimp", c.solimp, 3, 1e-4, 1.0);
  const YAML::Node robot = r.section(root, "robot");
  c.ground_clearance = r.scalar(robot, "ground_clearance", 0.0, 0.05);
  c.thigh_radius = r.scalar(robot, "thigh_radius", 0.001, 0.05);
  c.shank_radius = r.scalar(robot, "shank_radius", 0.001, 0.05);
  c.torque_speed_limit = r.flag(robot, "torque_speed_limit");
  auto present = [&](const char* key) { return robot.IsDefined() && robot.IsMap() && robot[key]; };  // optional keys
  if (present("self_collision")) c.self_collision = r.flag(robot, "self_collision");
  if (present("joint_dry_friction")) c.joint_dry_friction = r.scalar(robot, "joint_dry_friction", 0.0, 5.0);
  if (present("actuator")) {  // Cheetah-Software's Mini Cheetah values without it
    const YAML::Node a = r.section(robot, "actuator");
    c.battery_voltage = r.scalar(a, "battery_voltage", 1.0, 100.0);
    c.motor_kt = r.scalar(a, "motor_kt", 1e-3, 1.0);
    c.motor_resistance = r.scalar(a, "motor_resistance", 1e-3, 10.0);
  }
  if (root["sensor_noise"]) {  // optional: exact sensors without it
    const YAML::Node noise = r.section(root, "sensor_noise");
    c.joint_position_noise = r.scalar(noise, "joint_position", 0.0, 0.1);
    c.joint_velocity_noise = r.scalar(noise, "joint_velocity", 0.0, 10.0);
    c.gyro_noise = r.scalar(noise, "gyro", 0.0, 1.0);
    c.noise_seed = static_cast<unsigned>(r.integer(noise, "seed", 0, 4294967295LL, c.noise_seed));
  }
  if (root["command_latency"]) c.command_latency = r.scalar(root, "command_latency", 0.0, kMaxCommandLatency);
  readRandomization(r, root, &c.randomization);
  if (root["body_state_to_controller"]) c.body_state_to_controller = r.flag(root, "body_state_to_controller");
  const YAML::Node scene = r.section(root, "scene");
  c.obstacle_width = r.scalar(scene, "obstacle_width", 0.1, 20.0);
  c.aerial_thickness = r.scalar(scene, "aerial_thickness", 0.01, 5.0);
  c.desk_length = r.scalar(scene, "desk_length", 0.1, 20.0);
  r.rejectUnknownKeys();
  r.finish();
  return c;
}

std::string encodeSimConfig(const SimConfig& c) {
  std::string out;
  auto line = [&out](const char* key, double v) {
    char buf[64];
    std::snprintf(buf, sizeof(buf), " %.17g\n", v);
    out += key;
    out += buf;
  };
  auto text = [&out](const char* key, const std::string& v) { out += std::string(key) + " " + v + "\n"; };
  line("timestep", c.timestep);
  text("integrator", c.integrator);
  text("contact.cone", c.cone);
  line("contact.impratio", c.impratio);
  line("contact.friction", c.friction);
  line("contact.condim", c.condim);
  for (double v : c.solref) line("contact.solref", v);
  for (double v : c.solimp) line("contact.solimp", v);
  line("robot.ground_clearance", c.ground_clearance);
  line("robot.thigh_radius", c.thigh_radius);
  line("robot.shank_radius", c.shank_radius);
  line("robot.self_collision", c.self_collision);
  line("robot.torque_speed_limit", c.torque_speed_limit);
  // Only when set: the canonical text (and judge_crc) of a config without dry friction is what it was without the key.
  if (c.joint_dry_friction != 0.0) line("robot.joint_dry_friction", c.joint_dry_friction);
  line("robot.actuator.battery_voltage", c.battery_voltage);
  line("robot.actuator.motor_kt", c.motor_kt);
  line("robot.actuator.motor_resistance", c.motor_resistance);
  line("sensor_noise.joint_position", c.joint_position_noise);
  line("sensor_noise.joint_velocity", c.joint_velocity_noise);
  line("sensor_noise.gyro", c.gyro_noise);
  line("sensor_noise.seed", c.noise_seed);
  line("command_latency", c.command_latency);
  line("body_state_to_controller", c.body_state_to_controller);
  line("scene.obstacle_width", c.obstacle_width);
  line("scene.aerial_thickness", c.aerial_thickness);
  line("scene.desk_length", c.desk_length);
  const RandomizationRanges& g = c.randomization;
  for (double v : g.friction) line("randomization.friction", v);
  line("randomization.trunk_mass_fraction", g.trunk_mass_fraction);
  line("randomization.com_offset", g.com_offset);
  line("randomization.torque_constant_fraction", g.torque_constant_fraction);
  for (double v : g.command_latency) line("randomization.command_latency", v);
  line("randomization.landing_height", g.landing_height);
  line("randomization.stance_offset", g.stance_offset);
  return out;
}

std::string defaultSimConfigPath() { return ::jump::configDir() + "/sim/mujoco.yaml"; }

}  // namespace jump::sim
