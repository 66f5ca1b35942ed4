#include "jump_can/can_bridge.h"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <thread>

#include "jump/config_dir.h"
#include "jump_can/bus_manager.h"
#include "jump_can/can_config.h"
#include "jump_can/imu_frames.h"
#include "jump_can/joint_mapping.h"

namespace jump {
namespace can {
namespace {
using Clock = std::chrono::steady_clock;

std::string hex(uint32_t v) {
  char b[16];
  std::snprintf(b, sizeof(b), "%X", v);
  return b;
}

class CanBridge : public RobotBridge {
 public:
  CanBridge(const RobotModel& model, const CanConfig& config)
      : config_(config), bus_(config, model), imu_assembler_(config.imu.base_id) {
    if (config.imu.enabled) {
      CanSocketOptions o;
      o.filters = {CanFilter{config.imu.base_id, CAN_SFF_MASK & ~0x7u}};  // base..base+7
      // Data frames only: an error frame (e.g. CAN_ERR_RESTARTED = 0x100, eight zero bytes) masked to its
      // standard id would look like the quaternion frame.
      o.receive_error_frames = false;
      imu_socket_ = std::make_unique<CanSocket>(config.imu.interface, o);
    }
    // Enable: every motor must answer enter-motor-mode, else nothing moves.
    const std::vector<int> missing = bus_.sendSpecialToAll(SpecialFrame::kEnterMotorMode);
    if (!missing.empty()) {
      bus_.sendSpecialToAll(SpecialFrame::kExitMotorMode);
      std::string list;
      for (const std::string& p : bus_.problems()) list += "\n  - " + p;
      throw std::runtime_error("CAN bridge: " + std::to_string(missing.size()) +
                               " motor(s) did not answer enter-motor-mode:" + list);
    }
    if (config.zero_on_enable) bus_.sendSpecialToAll(SpecialFrame::kSetZero);
    if (imu_socket_ && !waitForImu(config.timing.special_frame_timeout_s * config.timing.special_frame_attempts)) {
      bus_.sendSpecialToAll(SpecialFrame::kExitMotorMode);
      throw std::runtime_error("CAN bridge: no IMU sample on " + config.imu.interface + " (ids 0x" +
                               hex(config.imu.base_id) + "..)");
    }
    // State from the enter-motor-mode answers until the first tick.
    for (int m = 0; m < kNumJoints; ++m) updateJoint(m);
    next_tick_ = Clock::now();
  }

  ~CanBridge() override {
    if (nonfinite_commands_ > 0) {
      std::cerr << "CAN bridge: " << nonfinite_commands_ << " non-finite joint command(s) replaced by damping\n";
    }
    if (overruns_ > 0) std::cerr << "CAN bridge: " << overruns_ << " tick(s) overran the control period\n";
    try {
      bus_.sendSpecialToAll(SpecialFrame::kExitMotorMode);  // disable: motors limp, not driven
    } catch (const std::exception& e) {
      std::cerr << "CAN bridge: exit motor mode failed: " << e.what() << "\n";
    }
  }

  std::string name() const override { return "can"; }

  bool read(RobotSensors* s) override {
    drainImu();
    s->time = time_;
    s->q = q_;
    s->qd = qd_;
    s->tau_est = tau_;
    s->orientation = imu_.orientation;
    s->gyro_B = imu_.gyro_B;
    s->accel_B = imu_.accel_B;
    s->has_body_position = imu_.has_body_position;
    s->pos_W = imu_.pos_W;
    s->vel_W = imu_.vel_W;
    s->motors_ok = bus_.motorsOk();
    const bool imu_ok = !config_.imu.enabled || (have_imu_ && ticks_since_imu_ < config_.imu.missed_ticks_to_fault);
    if (!s->motors_ok || !imu_ok) reportOnce(imu_ok);
    return s->motors_ok && imu_ok;
  }

  void write(const JointCommands& c) override {
    std::array<MotorCommand, kNumJoints> motor;
    for (int m = 0; m < kNumJoints; ++m) {
      JointCommand j{c.q_des[m], c.qd_des[m], c.kp[m], c.kd[m], c.tau_ff[m]};
      if (!(std::isfinite(j.q_des) && std::isfinite(j.qd_des) && std::isfinite(j.kp) && std::isfinite(j.kd) &&
            std::isfinite(j.tau_ff))) {
        // Never let a NaN become a position target: this joint gets damping only (or nothing) this tick.
        j = JointCommand{0, 0, 0, std::isfinite(c.kd[m]) && c.kd[m] > 0 ? c.kd[m] : 0, 0};
        ++nonfinite_commands_;
      }
      motor[m] = toMotor(config_.motors[m].map, j);
    }
    last_report_ = bus_.exchange(motor);
    for (int m = 0; m < kNumJoints; ++m) updateJoint(m);
    ++ticks_since_imu_;
    // The IMU frames of this tick follow the last reply; wait for them no longer than a reply deadline.
    if (imu_socket_ && config_.imu.synchronous) waitForImu(config_.timing.reply_deadline_s);
  }

  void advance(double dt) override {
    time_ += dt;
    if (config_.timing.realtime) {
      next_tick_ += std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(dt));
      const auto now = Clock::now();
      if (next_tick_ > now) {
        std::this_thread::sleep_until(next_tick_);
      } else if (now - next_tick_ > std::chrono::milliseconds(1)) {
        ++overruns_;
        // The robot did not wait for the late tick: the controller's clock (the trajectory's time) moves on with
        // the wall clock, and the tick grid restarts from now instead of catching up with a burst of ticks.
        time_ += std::chrono::duration<double>(now - next_tick_).count();
        next_tick_ = now;
      }
    }
  }

 private:
  void updateJoint(int m) {
    const MotorLink& l = bus_.link(m);
    if (!l.has_reply) return;
    const JointState s = toJoint(config_.motors[m].map, l.last_reply);
    q_[m] = s.q;
    qd_[m] = s.qd;
    tau_[m] = s.tau;
  }

  // Drains the IMU channel until a fresh sample is complete or `timeout_s` passes.
  bool waitForImu(double timeout_s) {
    const auto deadline =
        Clock::now() + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(timeout_s));
    for (;;) {
      if (drainImu()) return true;
      const auto now = Clock::now();
      if (now >= deadline || !imu_socket_->waitReadable(deadline - now)) return drainImu();
    }
  }

  // Reads every waiting IMU frame; true when a new complete sample arrived.
  bool drainImu() {
    if (!imu_socket_) return false;
    bool fresh = false;
    struct can_frame f;
    while (imu_socket_->receive(&f)) {
      imu_assembler_.add(f.can_id, f.data, f.can_dlc);  // flags included: extended/remote frames are refused
      if (imu_assembler_.complete()) {
        imu_ = imu_assembler_.sample();
        imu_assembler_.reset();
        have_imu_ = true;
        ticks_since_imu_ = 0;
        fresh = true;
      }
    }
    return fresh;
  }

  void reportOnce(bool imu_ok) {
    if (reported_) return;
    reported_ = true;
    std::cerr << "CAN bridge: fault at t = " << time_ << " s, the controller must damp:";
    for (const std::string& p : bus_.problems()) std::cerr << "\n  - " << p;
    if (!imu_ok) {
      std::cerr << "\n  - IMU channel " << config_.imu.interface << ": no fresh sample ("
                << imu_assembler_.refusedQuaternions() << " non-unit quaternion frame(s) refused)";
    }
    std::cerr << "\n";
  }

  CanConfig config_;
  BusManager bus_;
  std::unique_ptr<CanSocket> imu_socket_;
  ImuAssembler imu_assembler_;
  ImuSample imu_;
  bool have_imu_ = false;
  int ticks_since_imu_ = 0;
  JointVector q_{}, qd_{}, tau_{};
  double time_ = 0;
  TickReport last_report_;
  Clock::time_point next_tick_;
  uint64_t overruns_ = 0;
  uint64_t nonfinite_commands_ = 0;
  bool reported_ = false;
};

}  // namespace

std::unique_ptr<RobotBridge> makeCanBridge(const RobotModel& model, const std::string& config_path) {
  return std::make_unique<CanBridge>(model, loadCanConfig(config_path));
}

std::string defaultCanConfigPath() { return ::jump::configDir() + "/robot_interface/can.yaml"; }

}  // namespace can
}  // namespace jump
