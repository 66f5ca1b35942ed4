#include "jump_sim/sim_config.h"

#include <yaml-cpp/yaml.h>

#include "jump/yaml_fields.h"

namespace jump::sim {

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
  c.condim = static_cast<int>(r.scalar(contact, "condim", 1, 6));
  if (c.condim != 1 && c.condim != 3 && c.condim != 4 && c.condim != 6) c.condim = 3;
  r.numbers(contact, "solref", c.solref, 2, 1e-4, 10.0);
  r.numbers(contact, "solimp", c.solimp, 3, 1e-4, 1.0);
  const YAML::Node robot = r.section(root, "robot");
  c.ground_clearance = r.scalar(robot, "ground_clearance", 0.0, 0.05);
  c.thigh_radius = r.scalar(robot, "thigh_radius", 0.001, 0.05);
  c.shank_radius = r.scalar(robot, "shank_radius", 0.001, 0.05);
  c.torque_speed_limit = r.flag(robot, "torque_speed_limit");
  auto present = [&](const char* key) { return robot.IsDefined() && robot.IsMap() && robot[key]; };  // optional keys
  if (present("self_collision")) c.self_collision = r.flag(robot, "self_collision");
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
    c.noise_seed = static_cast<unsigned>(r.scalar(noise, "seed", 0, 4294967295.0));
  }
  if (root["body_state_to_controller"]) c.body_state_to_controller = r.flag(root, "body_state_to_controller");
  const YAML::Node scene = r.section(root, "scene");
  c.obstacle_width = r.scalar(scene, "obstacle_width", 0.1, 20.0);
  c.aerial_thickness = r.scalar(scene, "aerial_thickness", 0.01, 5.0);
  c.desk_length = r.scalar(scene, "desk_length", 0.1, 20.0);
  r.finish();
  return c;
}

std::string defaultSimConfigPath() { return std::string(JUMP_CONFIG_DIR) + "/sim/mujoco.yaml"; }

}  // namespace jump::sim
