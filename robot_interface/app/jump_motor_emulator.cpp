// jump_motor_emulator: the 12 motor controllers of a Mini Cheetah on CAN, with a plant behind them
// (docs/can-wiring.md "Emulator"). It speaks the firmware's side of the MIT protocol on the 4 motor buses of
// --config and publishes the body state on the IMU side channel. Plants: "mujoco" (the MuJoCo Mini Cheetah of
// sim/, standing at the origin) or "rigid" (12 independent joints, for driver tests).
//   jump_motor_emulator --can-config config/robot_interface/can_vcan.yaml --plant mujoco --exit-when-disabled
//     --report /tmp/emulator.yaml
// Faults: --drop-probability, --late-motor/--late-ms, --wrong-id-motor, --silent-motor/--silent-after-ticks,
// --garbage-every-ticks, --bus-off-at-tick (motor index = leg * 3 + joint, legs FR FL RR RL).
#include <CLI/CLI.hpp>

#include <algorithm>
#include <atomic>
#include <csignal>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <memory>
#include <optional>
#include <random>

#include "jump/robot_model.h"
#include "jump_can/can_bridge.h"
#include "jump_can/can_config.h"
#include "jump_can/motor_emulator.h"
#include "jump_cli/cli.h"

#include "jump/showcase_tasks.h"
#ifdef JUMP_HAVE_SIM
#include "jump_sim/mujoco_plant.h"
#include "jump_sim/plant_summary.h"
#include "jump_sim/sim_config.h"
#endif

using namespace jump;
using namespace jump::can;

namespace {

std::atomic<bool> g_stop{false};
void onSignal(int) { g_stop = true; }

#ifdef JUMP_HAVE_SIM
// The MuJoCo Mini Cheetah as the emulator's plant: joint torques in, joint state and body state out. What the
// sensors report follows the judge (sim config), as the simulator's own bridge does: white Gaussian noise on
// the encoders' position and speed and on the gyro (one sample per plant step, seeded), and the body position
// and velocity on the IMU channel only when `body_state_to_controller` is set (motion capture).
class MujocoJointPlant : public JointPlant {
 public:
  MujocoJointPlant(const RobotModel& robot, const sim::SimConfig& config, const JumpTask* scene)
      : plant_(robot, config, scene), noise_rng_(config.noise_seed) {
    plant_.resetToStand();
    refresh();
  }
  void step(const JointVector& tau, double dt) override {
    const int n = std::max(1, static_cast<int>(std::lround(dt / plant_.timestep())));
    for (int i = 0; i < n; ++i) {
      if (!plant_.step(tau)) break;
    }
    refresh();
    max_height_ = std::max(max_height_, state_.base_pos_W.z());
  }
  JointVector q() const override { return state_.q; }
  JointVector qd() const override { return state_.qd; }
  JointVector measuredQ() const override { return measured_q_; }
  JointVector measuredQd() const override { return measured_qd_; }
  ImuSample imu() const override {
    ImuSample s;
    s.orientation = state_.base_quat;
    s.gyro_B = measured_gyro_B_;
    s.accel_B = state_.accel_B;
    s.has_body_position = plant_.config().body_state_to_controller;
    s.pos_W = state_.base_pos_W;
    s.vel_W = state_.base_vel_W;
    return s;
  }
  double time() const override { return state_.time; }
  double timestep() const { return plant_.timestep(); }
  double maxHeight() const { return max_height_; }
  const sim::MujocoPlant& plant() const { return plant_; }

 private:
  void refresh() {
    plant_.state(&state_);
    const sim::SimConfig& c = plant_.config();
    measured_q_ = state_.q;
    measured_qd_ = state_.qd;
    measured_gyro_B_ = state_.omega_B;
    for (double& v : measured_q_) v += c.joint_position_noise * normal_(noise_rng_);
    for (double& v : measured_qd_) v += c.joint_velocity_noise * normal_(noise_rng_);
    for (int i = 0; i < 3; ++i) measured_gyro_B_[i] += c.gyro_noise * normal_(noise_rng_);
  }

  sim::MujocoPlant plant_;
  sim::PlantState state_;
  JointVector measured_q_{}, measured_qd_{};
  Vec3 measured_gyro_B_ = Vec3::Zero();
  std::mt19937 noise_rng_;
  std::normal_distribution<double> normal_{0.0, 1.0};
  double max_height_ = 0;
};
#endif

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Emulated Mini Cheetah motor controllers on CAN", "jump_motor_emulator"};
  std::string config_path = defaultCanConfigPath(), robot_path = defaultRobotConfigPath(), plant_name = "mujoco";
  std::string report_path, clock = "lockstep", scene, sim_config_path;
  double duration_s = 60, late_ms = 0;
  bool exit_when_disabled = false;
  double voltage = 0;
  EmulatorOptions options;
  FaultPlan& f = options.faults;
  app.add_option("--can-config", config_path, "robot-interface YAML (buses, ids, ranges, mapping)");
  app.add_option("--robot-config", robot_path, "robot YAML (default config/robot/mini_cheetah.yaml)");
  app.add_option("--plant", plant_name, "mujoco or rigid")->check(jump::cli::oneOf({"mujoco", "rigid"}, "plant"));
  app.add_option("--clock", clock, "lockstep: one control period per complete command set; realtime: wall clock")
      ->check(jump::cli::oneOf({"lockstep", "realtime"}, "clock"));
  app.add_option("--scene", scene, "mujoco plant: the obstacles of this showcase task (jump/showcase_tasks.h)")
      ->check(jump::cli::oneOf(showcaseTaskNames(), "scene"));
  app.add_option("--sim-config", sim_config_path, "mujoco plant: the judge's sim config (default: the shipped one)");
  app.add_option("--duration", duration_s, "serve at most this many seconds (wall clock; default 60)")
      ->check(jump::cli::positive());
  app.add_flag("--exit-when-disabled", exit_when_disabled, "exit once every motor left motor mode again");
  app.add_option("--report", report_path, "write statistics and the plant's final state (YAML) here");
  app.add_option("--bus-voltage", voltage, "V; > 0 adds the 7th reply byte");
  app.add_option("--drop-probability", f.drop_probability, "probability of dropping a reply")->check(jump::cli::range(0.0, 1.0));
  app.add_option("--seed", f.seed);
  app.add_option("--late-motor", f.late_motor);
  app.add_option("--late-ms", late_ms);
  app.add_option("--wrong-id-motor", f.wrong_id_motor);
  app.add_option("--silent-motor", f.silent_motor);
  app.add_option("--silent-after-ticks", f.silent_after_ticks);
  app.add_option("--garbage-every-ticks", f.garbage_every_ticks);
  app.add_option("--bus-off-at-tick", f.bus_off_at_tick);
  jump::cli::addRenamedOption(app, "--config", "--can-config");
  jump::cli::addRenamedOption(app, "--robot", "--robot-config");
  jump::cli::addRenamedOption(app, "--duration-s", "--duration");
  if (const int rc = jump::cli::parse(app, argc, argv); rc >= 0) return rc;
  f.late_delay_s = late_ms * 1e-3;
  options.lockstep = clock == "lockstep";
  if (voltage > 0) options.bus_voltage = voltage;

  std::signal(SIGINT, onSignal);
  std::signal(SIGTERM, onSignal);
  try {
    const RobotModel robot = loadRobotModel(robot_path);
    const CanConfig config = loadCanConfig(config_path);
    std::unique_ptr<JointPlant> plant;
#ifdef JUMP_HAVE_SIM
    MujocoJointPlant* mujoco = nullptr;
#endif
    if (plant_name == "mujoco") {
#ifdef JUMP_HAVE_SIM
      std::optional<JumpTask> scene_task;
      if (!scene.empty() && !(scene_task = showcaseTask(scene))) throw std::runtime_error("unknown scene " + scene);
      auto p = std::make_unique<MujocoJointPlant>(
          robot, sim::loadSimConfig(sim_config_path.empty() ? sim::defaultSimConfigPath() : sim_config_path),
          scene_task ? &*scene_task : nullptr);
      options.physics_dt = p->timestep();
      mujoco = p.get();
      plant = std::move(p);
#else
      throw std::runtime_error("built without the MuJoCo plant (target jump::sim missing); use --plant rigid");
#endif
    } else {
      plant = std::make_unique<RigidJointPlant>(robot.standJointVector());
    }
    MotorEmulator emulator(config, plant.get(), options);
    std::fprintf(stderr, "jump_motor_emulator: serving %s %s %s %s (IMU %s), plant %s, clock %s\n",
                 config.bus_interfaces[0].c_str(), config.bus_interfaces[1].c_str(), config.bus_interfaces[2].c_str(),
                 config.bus_interfaces[3].c_str(), config.imu.enabled ? config.imu.interface.c_str() : "off",
                 plant_name.c_str(), clock.c_str());
    const auto end = std::chrono::steady_clock::now() + std::chrono::duration_cast<std::chrono::nanoseconds>(
                                                            std::chrono::duration<double>(duration_s));
    while (!g_stop && std::chrono::steady_clock::now() < end) {
      emulator.spinOnce(std::chrono::milliseconds(5));
      if (exit_when_disabled && emulator.allExited()) break;
    }
    const EmulatorStats& s = emulator.stats();
    std::fprintf(stderr, "jump_motor_emulator: %llu ticks, %llu frames in, %llu replies out, all exited: %s\n",
                 static_cast<unsigned long long>(s.ticks), static_cast<unsigned long long>(s.frames_received),
                 static_cast<unsigned long long>(s.replies_sent), emulator.allExited() ? "yes" : "no");
    if (!report_path.empty()) {
      std::ofstream out(report_path);
      out << "ticks: " << s.ticks << "\nframes_received: " << s.frames_received << "\nreplies_sent: "
          << s.replies_sent << "\nreplies_dropped: " << s.replies_dropped << "\nspecial_frames: " << s.special_frames
          << "\ntimeouts: " << s.timeouts << "\nall_exited: " << (emulator.allExited() ? "true" : "false")
          << "\nany_motor_mode: " << (emulator.anyMotorMode() ? "true" : "false") << "\n";
      const JointVector q = plant->q();
      out << "final_q: [";
      for (int i = 0; i < kNumJoints; ++i) out << (i ? ", " : "") << q[i];
      out << "]\n";
#ifdef JUMP_HAVE_SIM
      if (mujoco) {
        out << "max_base_height_m: " << mujoco->maxHeight() << "\n";
        sim::writePlantSummary(out, mujoco->plant());
      } else {
        out << "plant_time_s: " << plant->time() << "\n";
      }
#else
      out << "plant_time_s: " << plant->time() << "\n";
#endif
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "jump_motor_emulator: %s\n", e.what());
    return jump::cli::kExitFailure;
  }
  return jump::cli::kExitOk;
}
