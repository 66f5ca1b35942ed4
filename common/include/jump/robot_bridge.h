#pragma once
// The seam between the controller and a robot back end (MuJoCo simulation, SocketCAN motors, test
// doubles). The controller reads sensors, computes joint commands, writes them and advances one control
// period; each back end applies the joint PD law at its own rate, as motor drivers do:
//   tau = tau_ff + kp (q_des - q) + kd (qd_des - qd), clamped to the motor's torque limit.
#include <string>

#include "jump/types.h"

namespace jump {

struct JointCommands {
  JointVector q_des{};   // rad
  JointVector qd_des{};  // rad/s
  JointVector kp{};      // Nm/rad
  JointVector kd{};      // Nm s/rad
  JointVector tau_ff{};  // Nm
};

struct RobotSensors {
  double time = 0;          // s, back-end clock
  JointVector q{};          // rad
  JointVector qd{};         // rad/s
  JointVector tau_est{};    // Nm, applied / measured joint torque
  // IMU: orientation body -> world, gyro and accelerometer in B.
  Quat orientation = Quat::Identity();
  Vec3 gyro_B = Vec3::Zero();   // rad/s
  Vec3 accel_B = Vec3::Zero();  // m/s^2 (specific force)
  // Body position and velocity in W when the back end knows them (simulation, motion capture).
  bool has_body_position = false;
  Vec3 pos_W = Vec3::Zero();
  Vec3 vel_W = Vec3::Zero();
  // Every motor answered within its deadline this tick.
  bool motors_ok = true;
};

class RobotBridge {
 public:
  virtual ~RobotBridge() = default;
  virtual std::string name() const = 0;
  // Latest sensor values; false when the back end has failed (the controller then goes to damping).
  virtual bool read(RobotSensors* sensors) = 0;
  // Joint commands for the next period.
  virtual void write(const JointCommands& commands) = 0;
  // Let `dt` seconds of robot time pass (the simulation steps physics, hardware waits for the tick).
  virtual void advance(double dt) = 0;
};

}  // namespace jump
