// Uses the installed package: the shipped robot and controller configuration (from the installed share
// directory, found without JUMP_CONFIG_DIR), a synthetic library, the controller on the test back end:
// Passive -> StandUp -> BalanceStand, then a few more ticks; a command signed and verified with jump::command_auth
// (a forged one refused); the shipped process config read with jump::ctrl_process. argv[1]: the expected
// configuration directory.
#include <cstdio>
#include <string>

#include "jump/config_dir.h"
#include "jump/robot_model.h"
#include "jump_fsm/jump_controller.h"
#include "jump_fsm/synthetic_jump.h"
#include "jump_ctrl/command_auth.h"
#include "jump_ctrl/process_config.h"
#include "jump_fsm/test_bridge.h"

namespace {
int fail(const std::string& why) {
  std::fprintf(stderr, "jump_consumer: FAILED: %s\n", why.c_str());
  return 1;
}
}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) return fail("usage: jump_consumer EXPECTED_CONFIG_DIR");
  const std::string expected = argv[1];
  if (jump::configDir() != expected) return fail("configDir() is " + jump::configDir() + ", expected " + expected);
  const std::string robot_path = jump::defaultRobotConfigPath();
  const std::string controller_path = jump::fsm::defaultControllerConfigPath();
  if (robot_path.rfind(expected, 0) != 0) return fail("robot config not from the package: " + robot_path);
  if (controller_path.rfind(expected, 0) != 0) return fail("controller config not from the package: " + controller_path);

  const jump::RobotModel model = jump::loadRobotModel(robot_path);
  const jump::fsm::ControllerConfig config = jump::fsm::loadControllerConfig(controller_path);
  const jump::TrajectoryLibrary library = jump::fsm::makeSyntheticLibrary(model);
  jump::fsm::JumpController controller(model, config, &library);
  jump::fsm::TestRobotBridge bridge(model);

  std::string why;
  jump::fsm::runControlLoop(bridge, controller, controller.dt(), 10);
  if (!controller.requestControlMode(jump::fsm::ControlMode::kStandUp, &why)) return fail("stand up refused: " + why);
  const long ticks = static_cast<long>((config.stand_up_duration + 0.5) / controller.dt());
  const long ran = jump::fsm::runControlLoop(bridge, controller, controller.dt(), ticks);
  const jump::fsm::JumpStatus s = controller.status();
  std::printf("jump_consumer: %ld ticks, state %s, standing %d, CoM z %.3f m, config %s\n", ran + 10,
              jump::fsm::fsmStateName(s.state), s.standing ? 1 : 0, bridge.bodyPositionW().z(), expected.c_str());
  if (s.state != jump::fsm::FsmStateName::kBalanceStand) return fail("not in BalanceStand after the stand-up");
  if (!s.fault.empty()) return fail("fault: " + s.fault);
  if (bridge.trunkTouching()) return fail("trunk still on the floor");

  // A signed jump command verifies; the same command with a flipped bit does not.
  namespace auth = jump::fsm::auth;
  auth::Key key{};
  for (size_t i = 0; i < key.size(); ++i) key[i] = static_cast<uint8_t>(i * 7 + 1);
  jump_command_lcmt cmd{};
  cmd.timestamp_us = 1000000;
  cmd.sequence = 1;
  auth::sign(key, &cmd);
  auth::CommandVerifier verifier(key, 0.5);
  jump_command_lcmt forged = cmd;
  forged.sequence = 2;
  const auth::Verdict forged_verdict = verifier.check(forged, cmd.timestamp_us);
  if (forged_verdict != auth::Verdict::kBadMac) return fail(std::string("forged command: ") + auth::verdictName(forged_verdict));
  const auth::Verdict verdict = verifier.check(cmd, cmd.timestamp_us);
  if (verdict != auth::Verdict::kAccepted) return fail(std::string("signed command: ") + auth::verdictName(verdict));

  // The process config comes from the package too.
  const std::string process_path = jump::fsm::defaultProcessConfigPath();
  if (process_path.rfind(expected, 0) != 0) return fail("process config not from the package: " + process_path);
  const jump::fsm::ProcessConfig process = jump::fsm::loadProcessConfig(process_path);
  std::printf("jump_consumer: signed command %s, forged %s; process config: status on '%s' at %.0f Hz\n",
              auth::verdictName(verdict), auth::verdictName(forged_verdict), process.channels.jump_status.c_str(),
              process.rates.jump_status);

  // Overrides: the API first, then the environment.
  jump::setConfigDir("/nonexistent/api");
  if (jump::configDir() != "/nonexistent/api") return fail("setConfigDir() not honoured");
  jump::setConfigDir("");
  if (jump::configDir() != expected) return fail("setConfigDir(\"\") did not restore the package directory");
  std::printf("jump_consumer: OK\n");
  return 0;
}
