#pragma once
// The SocketCAN back end behind the controller's seam (jump/robot_bridge.h): 12 Mini Cheetah motor
// controllers on 4 CAN buses (one leg per bus, motor ids 1 ab/ad, 2 hip, 3 knee), spoken to with the MIT
// motor protocol (docs/can-wiring.md). The bridge enters motor mode on construction and exits it on
// destruction. write() sends the 12 commands and collects the 12 replies before a deadline; read() returns
// false (and motors_ok = false) as soon as a motor's link is lost or a bus is off, so the controller goes to
// its damping state. Body orientation comes from an IMU side channel (docs/can-wiring.md, "IMU frames").
#include <memory>
#include <string>

#include "jump/robot_bridge.h"
#include "jump/robot_model.h"

namespace jump {
namespace can {

// `config_path`: a robot-interface YAML (default config/robot_interface/can.yaml). Throws ConfigError for a bad
// file and std::runtime_error (with strerror) when an interface cannot be opened or a motor does not answer the
// enter-motor-mode frame.
std::unique_ptr<jump::RobotBridge> makeCanBridge(const jump::RobotModel& model, const std::string& config_path);

// The shipped default: $JUMP_CONFIG_DIR/robot_interface/can.yaml.
std::string defaultCanConfigPath();

}  // namespace can
}  // namespace jump
