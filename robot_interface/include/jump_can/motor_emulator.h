#pragma once
// An emulated robot on CAN: 12 MotorFirmware instances on the 4 motor buses, a joint-space plant behind them,
// the IMU side channel, and fault injection. Used by the jump_motor_emulator program and by the in-guest tests.
//
// Clock. In lock-step mode (default, for emulated and TCG-slow machines) the plant advances one control period
// each time every motor has received a command since the last step: first the tick's replies go out (state at
// the tick's instant), then the IMU frames of that same instant, then the plant steps with the new commands.
// The controller therefore sees state one tick old, like on the robot, where data come back at the end of the
// tick's exchange. The firmware's clock (its 25 ms command timeout) is then the plant's clock. In real-time
// mode the plant and the firmware clock follow the wall clock instead.
#include <atomic>
#include <chrono>
#include <cstdint>
#include <deque>
#include <memory>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include "jump_can/can_config.h"
#include "jump_can/can_socket.h"
#include "jump_can/imu_frames.h"
#include "jump_can/motor_firmware.h"

namespace jump {
namespace can {

// What the motors drive: joint-frame torques in, joint-frame state out.
class JointPlant {
 public:
  virtual ~JointPlant() = default;
  // Applies joint torques (Nm) for dt seconds.
  virtual void step(const JointVector& tau_joint, double dt) = 0;
  virtual JointVector q() const = 0;   // rad
  virtual JointVector qd() const = 0;  // rad/s
  // What the motors' encoders report in their replies (the impedance law acts on q() and qd()): the true
  // state unless the plant models sensor noise.
  virtual JointVector measuredQ() const { return q(); }    // rad
  virtual JointVector measuredQd() const { return qd(); }  // rad/s
  virtual ImuSample imu() const = 0;   // body state (sequence number is set by the emulator)
  virtual double time() const = 0;     // s, plant clock
};

// Each joint an independent inertia with viscous damping and no gravity: for tests of the drivers, not of
// jumping. Starts at `q0`, IMU level and still.
class RigidJointPlant : public JointPlant {
 public:
  RigidJointPlant(const JointVector& q0, double inertia = 0.02, double damping = 0.05);
  void step(const JointVector& tau_joint, double dt) override;
  JointVector q() const override { return q_; }
  JointVector qd() const override { return qd_; }
  ImuSample imu() const override;
  double time() const override { return time_; }
  const JointVector& lastTorque() const { return tau_; }

 private:
  JointVector q_, qd_{}, tau_{};
  double inertia_, damping_, time_ = 0;
};

// Faults to inject; motor indices are leg * 3 + joint, -1 = none.
struct FaultPlan {
  double drop_probability = 0;     // each reply dropped with this probability
  uint64_t seed = 1;
  int late_motor = -1;             // this motor's replies are sent late_delay_s after the frame
  double late_delay_s = 0;
  int wrong_id_motor = -1;         // this motor's replies carry id + 8
  int silent_motor = -1;           // stops replying (and driving: firmware crash) after silent_after_ticks
  uint64_t silent_after_ticks = 0;
  int garbage_every_ticks = 0;     // every N ticks on every bus: a 3-byte frame, a reply of id 9, and a reply
                                   // whose position code is 0xFFFF (out of the joint's range)
  uint64_t bus_off_at_tick = 0;    // at this tick an error frame (CAN_ERR_BUSOFF) on bus 0 (vcan lets us)
};

struct EmulatorOptions {
  bool lockstep = true;
  double physics_dt = 0.0005;       // s, impedance law re-evaluated and plant stepped at this rate
  double command_timeout_s = 0.025; // firmware timeout
  std::optional<double> bus_voltage;  // V; when set replies carry the 7th byte
  FaultPlan faults;
};

struct EmulatorStats {
  uint64_t ticks = 0;              // plant steps of one control period (lock-step)
  uint64_t frames_received = 0;
  uint64_t replies_sent = 0;
  uint64_t replies_dropped = 0;    // by fault injection
  uint64_t special_frames = 0;
  uint64_t timeouts = 0;           // motors found timed out at a step
  uint64_t exits = 0;              // exit-motor-mode frames received
  uint64_t garbage_sent = 0;       // injected frames of each kind (short, unknown id, out of range), all buses
  uint64_t send_failures = 0;      // frames the kernel refused (transmit queue full, socket error)
  uint64_t socket_errors = 0;      // send/receive calls that failed (e.g. ENETDOWN: an interface went down)
};

class MotorEmulator {
 public:
  // Opens the motor buses and the IMU channel of `config` (throws CanError). `plant` must outlive this.
  MotorEmulator(const CanConfig& config, JointPlant* plant, const EmulatorOptions& options);

  // Serves until `stop` becomes true or `max_wall_s` passes (wall clock).
  void run(const std::atomic<bool>& stop, double max_wall_s);
  // Waits up to `timeout` for frames and handles them (and due late replies, and real-time steps).
  void spinOnce(std::chrono::nanoseconds timeout);

  const EmulatorStats& stats() const { return stats_; }
  const MotorFirmware& firmware(int motor) const { return firmware_[motor]; }
  bool anyMotorMode() const;
  bool allExited() const;  // every motor received exit after having been in motor mode

 private:
  struct Pending {
    std::chrono::steady_clock::time_point due;
    int bus;
    struct can_frame frame;
  };
  double now() const;  // s, the firmware clock: plant time in lock-step, wall time since construction in real time
  void handle(int bus, const struct can_frame& frame);
  void sendReply(int motor);
  void queueOrSend(int bus, const struct can_frame& frame, double delay_s);
  bool send(int bus, const struct can_frame& frame);
  bool send(int bus, uint32_t id, const uint8_t* data, int length);
  void stepPlant(double dt, double firmware_time);
  void advanceRealTimePlant();  // real time only: steps the plant up to the wall clock
  void completeTick();
  void publishImu();
  void injectGarbage();
  double rawPosition(int motor) const;
  double rawVelocity(int motor) const;

  CanConfig config_;
  JointPlant* plant_;
  EmulatorOptions options_;
  std::vector<CanSocket> buses_;
  std::unique_ptr<CanSocket> imu_;
  std::vector<MotorFirmware> firmware_;
  std::vector<bool> commanded_;  // received a command since the last lock-step step
  std::vector<bool> was_enabled_, exited_;
  std::deque<Pending> pending_;
  std::mt19937_64 rng_;
  std::chrono::steady_clock::time_point start_;
  double realtime_plant_clock_ = 0;
  uint16_t imu_sequence_ = 0;
  bool publish_imu_now_ = false;
  EmulatorStats stats_;
};

}  // namespace can
}  // namespace jump
