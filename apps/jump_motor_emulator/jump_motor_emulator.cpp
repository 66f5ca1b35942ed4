// jump_motor_emulator: the 12 motor controllers of a Mini Cheetah on CAN, with a plant behind them
// (docs/can-wiring.md "Emulator"). It speaks the firmware's side of the MIT protocol on the 4 motor buses of
// --config and publishes the body state on the IMU side channel. Plants: "mujoco" (the MuJoCo Mini Cheetah of
// sim/, standing at the origin: jump_sim/mujoco_joint_plant.h) or "rigid" (12 independent joints, for driver tests).
//   jump_motor_emulator --can-config config/robot_interface/can_vcan.yaml --plant mujoco --exit-when-disabled
//     --report /tmp/emulator.yaml
// Faults: --drop-probability, --late-motor/--late-ms, --wrong-id-motor, --silent-motor/--silent-after-ticks,
// --garbage-every-ticks, --bus-off-at-tick (motor index = leg * 3 + joint, legs FR FL RR RL).
#include <CLI/CLI.hpp>

#include <atomic>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <fstream>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>

#include "jump/robot_model.h"
#include "jump/showcase_tasks.h"
#include "jump_can/can_bridge.h"  // defaultCanConfigPath
#include "jump_can/can_config.h"
#include "jump_can/motor_emulator.h"
#include "jump_cli/cli.h"
#ifdef JUMP_HAVE_SIM
#include "jump_sim/mujoco_joint_plant.h"
#include "jump_sim/plant_summary.h"
#include "jump_sim/sim_config.h"
#endif

using namespace jump;
using namespace jump::can;

namespace {

std::atomic<bool> g_stop{false};
void onSignal(int) { g_stop = true; }

struct Args {
  std::string config_path = defaultCanConfigPath(), robot_path = defaultRobotConfigPath(), plant_name = "mujoco";
  std::string report_path, clock = "lockstep", scene, sim_config_path;
  double duration_s = 60, late_ms = 0, voltage = 0;
  bool exit_when_disabled = false;
  EmulatorOptions options;
};

void addOptions(CLI::App& app, Args& a) {
  FaultPlan& f = a.options.faults;
  app.add_option("--can-config", a.config_path, "robot-interface YAML (buses, ids, ranges, mapping)");
  app.add_option("--robot-config", a.robot_path, "robot YAML (default config/robot/mini_cheetah.yaml)");
  app.add_option("--plant", a.plant_name, "mujoco or rigid")->check(jump::cli::oneOf({"mujoco", "rigid"}, "plant"));
  app.add_option("--clock", a.clock, "lockstep: one control period per complete command set; realtime: wall clock")
      ->check(jump::cli::oneOf({"lockstep", "realtime"}, "clock"));
  app.add_option("--scene", a.scene, "mujoco plant: the obstacles of this showcase task (jump/showcase_tasks.h)")
      ->check(jump::cli::oneOf(showcaseTaskNames(), "scene"));
  app.add_option("--sim-config", a.sim_config_path, "mujoco plant: the judge's sim config (default: the shipped one)");
  app.add_option("--duration", a.duration_s, "serve at most this many seconds (wall clock; default 60)")
      ->check(jump::cli::positive());
  app.add_flag("--exit-when-disabled", a.exit_when_disabled, "exit once every motor left motor mode again");
  app.add_option("--report", a.report_path, "write statistics and the plant's final state (YAML) here");
  app.add_option("--bus-voltage", a.voltage, "V; > 0 adds the 7th reply byte");
  app.add_option("--drop-probability", f.drop_probability, "probability of dropping a reply")->check(jump::cli::range(0.0, 1.0));
  app.add_option("--seed", f.seed);
  app.add_option("--late-motor", f.late_motor);
  app.add_option("--late-ms", a.late_ms);
  app.add_option("--wrong-id-motor", f.wrong_id_motor);
  app.add_option("--silent-motor", f.silent_motor);
  app.add_option("--silent-after-ticks", f.silent_after_ticks);
  app.add_option("--garbage-every-ticks", f.garbage_every_ticks);
  app.add_option("--bus-off-at-tick", f.bus_off_at_tick);
  jump::cli::addRenamedOption(app, "--config", "--can-config");
  jump::cli::addRenamedOption(app, "--robot", "--robot-config");
  jump::cli::addRenamedOption(app, "--duration-s", "--duration");
}

// The plant the motors drive; sets the emulator's physics step for the MuJoCo plant.
std::unique_ptr<JointPlant> makePlant(const RobotModel& robot, Args& a) {
  if (a.plant_name != "mujoco") return std::make_unique<RigidJointPlant>(robot.standJointVector());
#ifdef JUMP_HAVE_SIM
  std::optional<JumpTask> scene_task;
  if (!a.scene.empty() && !(scene_task = showcaseTask(a.scene))) throw std::runtime_error("unknown scene " + a.scene);
  auto p = std::make_unique<sim::MujocoJointPlant>(
      robot, sim::loadSimConfig(a.sim_config_path.empty() ? sim::defaultSimConfigPath() : a.sim_config_path),
      scene_task ? &*scene_task : nullptr);
  a.options.physics_dt = p->timestep();
  return p;
#else
  throw std::runtime_error("built without the MuJoCo plant (target jump::sim_can missing); use --plant rigid");
#endif
}

void writeReport(const std::string& path, const MotorEmulator& emulator, const JointPlant& plant) {
  const EmulatorStats& s = emulator.stats();
  std::ofstream out(path);
  out << "ticks: " << s.ticks << "\nframes_received: " << s.frames_received << "\nreplies_sent: "
      << s.replies_sent << "\nreplies_dropped: " << s.replies_dropped << "\nspecial_frames: " << s.special_frames
      << "\ntimeouts: " << s.timeouts << "\nall_exited: " << (emulator.allExited() ? "true" : "false")
      << "\nany_motor_mode: " << (emulator.anyMotorMode() ? "true" : "false") << "\n";
  const JointVector q = plant.q();
  out << "final_q: [";
  for (int i = 0; i < kNumJoints; ++i) out << (i ? ", " : "") << q[i];
  out << "]\n";
#ifdef JUMP_HAVE_SIM
  if (const auto* mujoco = dynamic_cast<const sim::MujocoJointPlant*>(&plant)) {
    out << "max_base_height_m: " << mujoco->maxHeight() << "\n";
    sim::writePlantSummary(out, mujoco->plant());
    return;
  }
#endif
  out << "plant_time_s: " << plant.time() << "\n";
}

void serve(const Args& a, const CanConfig& config, JointPlant* plant) {
  MotorEmulator emulator(config, plant, a.options);
  std::fprintf(stderr, "jump_motor_emulator: serving %s %s %s %s (IMU %s), plant %s, clock %s\n",
               config.bus_interfaces[0].c_str(), config.bus_interfaces[1].c_str(), config.bus_interfaces[2].c_str(),
               config.bus_interfaces[3].c_str(), config.imu.enabled ? config.imu.interface.c_str() : "off",
               a.plant_name.c_str(), a.clock.c_str());
  const auto end = std::chrono::steady_clock::now() + std::chrono::duration_cast<std::chrono::nanoseconds>(
                                                          std::chrono::duration<double>(a.duration_s));
  while (!g_stop && std::chrono::steady_clock::now() < end) {
    emulator.spinOnce(std::chrono::milliseconds(5));
    if (a.exit_when_disabled && emulator.allExited()) break;
  }
  const EmulatorStats& s = emulator.stats();
  std::fprintf(stderr, "jump_motor_emulator: %llu ticks, %llu frames in, %llu replies out, all exited: %s\n",
               static_cast<unsigned long long>(s.ticks), static_cast<unsigned long long>(s.frames_received),
               static_cast<unsigned long long>(s.replies_sent), emulator.allExited() ? "yes" : "no");
  if (!a.report_path.empty()) writeReport(a.report_path, emulator, *plant);
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Emulated Mini Cheetah motor controllers on CAN", "jump_motor_emulator"};
  Args a;
  addOptions(app, a);
  if (const int rc = jump::cli::parse(app, argc, argv); rc >= 0) return rc;
  a.options.faults.late_delay_s = a.late_ms * 1e-3;
  a.options.lockstep = a.clock == "lockstep";
  if (a.voltage > 0) a.options.bus_voltage = a.voltage;

  std::signal(SIGINT, onSignal);
  std::signal(SIGTERM, onSignal);
  try {
    const RobotModel robot = loadRobotModel(a.robot_path);
    const CanConfig config = loadCanConfig(a.config_path);
    const std::unique_ptr<JointPlant> plant = makePlant(robot, a);
    serve(a, config, plant.get());
  } catch (const std::exception& e) {
    std::fprintf(stderr, "jump_motor_emulator: %s\n", e.what());
    return jump::cli::kExitFailure;
  }
  return jump::cli::kExitOk;
}
