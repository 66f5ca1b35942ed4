#pragma once
// An in-process robot back end for tests and `jump_ctrl --backend test`: no MuJoCo, real (if crude)
// physics so the controller's stand-up, push, flight, touchdown detection and landing all run:
//  - trunk level at all times (attitude can be overridden for fault tests), a point mass moving in x and z;
//  - each joint a rotor inertia driven by the motor law tau = tau_ff + kp (q_des - q) + kd (qd_des - qd)
//    (clamped to the robot's torque limit) plus the ground force mapped through the leg Jacobian;
//  - feet and trunk touch a flat floor at z = 0 through spring-dampers with Coulomb friction.
// The IMU's accelerometer reads the specific force (floor forces / mass: zero in free fall).
// Fault injection: failed reads, motors not ok, NaN sensors, a forced attitude.
#include <memory>

#include "jump/robot_bridge.h"
#include "jump/robot_model.h"

namespace jump::fsm {

struct TestBridgeOptions {
  double physics_dt = 2.5e-4;      // s, integration step (advance() sub-steps)
  double joint_inertia = 0.01;     // kg m^2 reflected at each joint (rotor + link)
  double ground_stiffness = 2e4;   // N/m per contact
  double ground_damping = 400.0;   // N s/m per contact
  double friction = 0.7;           // Coulomb friction coefficient of feet on the floor
  bool start_lying = true;         // legs folded, trunk on the floor; false: standing at stand_q
};

class TestRobotBridge : public RobotBridge {
 public:
  TestRobotBridge(const RobotModel& model, const TestBridgeOptions& options = TestBridgeOptions());
  ~TestRobotBridge() override;
  std::string name() const override { return "test"; }
  bool read(RobotSensors* sensors) override;
  void write(const JointCommands& commands) override;
  void advance(double dt) override;

  // Fault injection.
  void setReadFails(bool fails);
  void setMotorsOk(bool ok);
  void setAccelerometer(bool present);         // false: accel_B reads zero (an IMU without accelerometer)
  void setSensorNan(bool nan);                 // q of joint 0 reads NaN
  void forceOrientation(bool on, const Quat& orientation_W_B = Quat::Identity());

  // Ground truth for assertions.
  double time() const;
  Vec3 bodyPositionW() const;
  Vec3 bodyVelocityW() const;
  int feetInContact() const;
  bool trunkTouching() const;
  const JointVector& jointPositions() const;
  const JointVector& appliedTorques() const;
  const JointCommands& lastCommands() const;

 private:
  struct State;
  std::unique_ptr<State> s_;
};

// The same law the motor drivers (and every back end) apply, Eq. 15: tau = tau_ff + kp (q_des - q) +
// kd (qd_des - qd), clamped to +-tau_max of the joint type.
double motorTorque(const JointCommands& c, int joint, double q, double qd, double tau_max);

}  // namespace jump::fsm
