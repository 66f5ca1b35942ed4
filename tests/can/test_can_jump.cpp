// A whole jump over CAN (guest only, `scripts/can/run_hil.sh --suite jump`): the jump_motor_emulator process
// with the MuJoCo Mini Cheetah behind its 12 emulated motors on vcan0..vcan3 (IMU on vcan4), and
// jump::fsm::JumpController driving it through the CAN bridge: enable, stand up, balance, a 0.2 m front hop
// from the synthetic library, touchdown, landing, stand again, disable. The emulator's report (ground truth of
// the plant) must show a real flight and an upright landing near the target.
#include <gtest/gtest.h>

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <thread>

#include <yaml-cpp/yaml.h>

#include "jump/robot_model.h"
#include "jump/config_dir.h"
#include "jump_can/can_bridge.h"
#include "jump_fsm/controller_config.h"
#include "jump_fsm/jump_controller.h"
#include "jump_fsm/synthetic_jump.h"

extern char** environ;

using namespace jump;

namespace {

const std::string kVcanConfig = ::jump::configDir() + "/robot_interface/can_vcan.yaml";

pid_t spawnEmulator(const std::string& report, const std::string& log) {
  std::vector<std::string> args = {JUMP_EMULATOR_PATH, "--can-config", kVcanConfig, "--plant", "mujoco",
                                   "--exit-when-disabled", "--duration", "600", "--report", report};
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, STDERR_FILENO, log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  pid_t pid = -1;
  const int rc = posix_spawn(&pid, argv[0], &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  return rc == 0 ? pid : -1;
}

// The emulator needs a moment to build its MuJoCo model: retry until the motors answer.
std::unique_ptr<RobotBridge> connect(const RobotModel& model) {
  const auto end = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  for (;;) {
    try {
      return can::makeCanBridge(model, kVcanConfig);
    } catch (const std::runtime_error& e) {
      if (std::chrono::steady_clock::now() > end) throw;
      std::this_thread::sleep_for(std::chrono::milliseconds(200));
    }
  }
}

}  // namespace

TEST(CanJump, EnableStandJumpLandDisableAgainstTheMuJoCoPlant) {
  const RobotModel model = loadRobotModel(defaultRobotConfigPath());
  fsm::ControllerConfig cfg = fsm::loadControllerConfig(fsm::defaultControllerConfigPath());
  cfg.selector_tolerance = 0.05;  // the synthetic library has 0.1 m steps: take the nearest entry
  cfg.allow_uncertified = true;   // its entries are a kinematic fixture, never certified in simulation
  const TrajectoryLibrary library = fsm::makeSyntheticLibrary(model, {0.1, 0.2, 0.3});
  const std::string dir = ::testing::TempDir();
  const std::string report = dir + "/can_jump_emulator.yaml", log = dir + "/can_jump_emulator.log";
  const pid_t emulator = spawnEmulator(report, log);
  ASSERT_GT(emulator, 0) << "cannot start " << JUMP_EMULATOR_PATH;

  fsm::JumpStatus final_status;
  double stood_at = -1, jumped_at = -1, seconds = 0;
  {
    fsm::JumpController ctrl(model, cfg, &library);
    std::unique_ptr<RobotBridge> bridge = connect(model);  // enable: enter motor mode on all 12
    const double dt = ctrl.dt();
    std::string why;
    ASSERT_TRUE(ctrl.requestControlMode(fsm::ControlMode::kStandUp, &why)) << why;
    // Stand up and balance.
    for (; seconds < 4.0; seconds += dt) {
      fsm::runControlLoop(*bridge, ctrl, dt, 1);
      const fsm::JumpStatus s = ctrl.status();
      ASSERT_NE(s.state, fsm::FsmStateName::kDamping) << s.fault;
      if (s.state == fsm::FsmStateName::kBalanceStand && s.standing &&
          seconds > cfg.stand_up_duration + cfg.standing_min_time + 0.1) {
        stood_at = seconds;
        break;
      }
    }
    ASSERT_GT(stood_at, 0) << "never stood";
    // Jump.
    JumpTask task = defaultTask(JumpFamily::kFrontJump);
    task.distance = 0.2;
    ASSERT_TRUE(ctrl.requestJump(task, 1, &why)) << why;
    jumped_at = seconds;
    for (; seconds < jumped_at + 2.5; seconds += dt) {
      fsm::runControlLoop(*bridge, ctrl, dt, 1);
      const fsm::JumpStatus s = ctrl.status();
      ASSERT_NE(s.state, fsm::FsmStateName::kDamping) << s.fault;
      if (s.jumps_completed == 1 && s.state == fsm::FsmStateName::kBalanceStand && seconds > jumped_at + 1.0) break;
    }
    final_status = ctrl.status();
  }  // disable: the bridge exits motor mode on all 12, the emulator then exits
  int wstatus = 0;
  ASSERT_EQ(waitpid(emulator, &wstatus, 0), emulator);
  {
    std::ifstream in(log);
    std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    std::printf("emulator log:\n%s", text.c_str());
  }
  ASSERT_TRUE(WIFEXITED(wstatus) && WEXITSTATUS(wstatus) == 0) << "emulator exit status " << wstatus;

  EXPECT_EQ(final_status.jumps_completed, 1u) << final_status.fault;
  EXPECT_EQ(final_status.state, fsm::FsmStateName::kBalanceStand);
  EXPECT_TRUE(final_status.touchdown_detected);
  EXPECT_EQ(final_status.selected_entry, "synthetic_front_20");

  const YAML::Node r = YAML::LoadFile(report);
  std::printf("stood at %.3f s, jumped at %.3f s, done at %.3f s; touchdown %.3f s (planned %.3f)\n", stood_at,
              jumped_at, seconds, final_status.touchdown_time, final_status.planned_touchdown_time);
  std::printf("emulator report:\n%s\n", YAML::Dump(r).c_str());
  EXPECT_TRUE(r["all_exited"].as<bool>()) << "every motor must leave motor mode at the end";
  EXPECT_FALSE(r["plant_failed"].as<bool>());
  // Lock-step: one plant period per controller tick.
  EXPECT_NEAR(r["plant_time_s"].as<double>(), seconds, 0.05);
  // A real flight, an upright landing near the target, nothing but feet on the ground.
  EXPECT_GT(r["max_base_height_m"].as<double>(), model.standHeight() + 0.04);
  const std::vector<double> pos = r["final_base_pos_W"].as<std::vector<double>>();
  EXPECT_NEAR(pos[0], 0.2, 0.12);
  EXPECT_NEAR(pos[2], model.standHeight(), 0.05);
  EXPECT_GT(r["final_body_up_z"].as<double>(), 0.97);
  EXPECT_EQ(r["non_foot_contacts"].as<int>(), 0);
}
