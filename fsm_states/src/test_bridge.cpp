#include "jump_fsm/test_bridge.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "jump/leg_kinematics.h"

namespace jump::fsm {

double motorTorque(const JointCommands& c, int i, double q, double qd, double tau_max) {
  const double t = c.tau_ff[i] + c.kp[i] * (c.q_des[i] - q) + c.kd[i] * (c.qd_des[i] - qd);
  return std::max(-tau_max, std::min(tau_max, t));
}

struct TestRobotBridge::State {
  State(const RobotModel& m, const TestBridgeOptions& o) : model(m), opt(o), kin(m) {}
  RobotModel model;
  TestBridgeOptions opt;
  LegKinematics kin;
  double time = 0;
  Vec3 pos_W = Vec3::Zero(), vel_W = Vec3::Zero();  // CoM (trunk level)
  JointVector q{}, qd{}, tau{};
  JointCommands cmd{};
  int contacts = 0;
  bool trunk_touching = false;
  Vec3 contact_force_W = Vec3::Zero();  // N, sum of floor forces of the last step (the IMU's specific force x m)
  bool accelerometer = true;
  bool read_fails = false, motors_ok = true, sensor_nan = false, force_orientation = false;
  Quat forced = Quat::Identity();

  // Spring-damper contact with a viscous-capped Coulomb friction, force on the body at the point (W).
  Vec3 contactForce(double height, const Vec3& v) const {
    const double pen = -height;
    if (pen <= 0) return Vec3::Zero();
    const double fn = std::max(0.0, opt.ground_stiffness * pen - opt.ground_damping * v.z());
    const double cap = opt.friction * fn;
    const double fx = std::max(-cap, std::min(cap, -4.0 * opt.ground_damping * v.x()));
    const double fy = std::max(-cap, std::min(cap, -4.0 * opt.ground_damping * v.y()));
    return Vec3(fx, fy, fn);
  }

  void step(double h) {
    Vec3 f_body = Vec3(0, 0, -model.mass * model.gravity);
    contacts = 0;
    JointVector tau_ext{};
    for (int leg = 0; leg < kNumLegs; ++leg) {
      const Vec3 ql = legJoints(q, leg);
      const Vec3 qdl = legJoints(qd, leg);
      const Vec3 foot_W = pos_W + kin.footInBody(leg, ql);  // trunk level: B axes = W axes
      const Mat3 J = kin.jacobian(leg, ql);
      const Vec3 v_foot = vel_W + J * qdl;
      const Vec3 f = contactForce(foot_W.z() - model.foot_radius, v_foot);
      if (f.z() > 0) ++contacts;
      f_body += f;
      const Vec3 t = J.transpose() * f;  // ground force on the foot, through the leg
      for (int j = 0; j < 3; ++j) tau_ext[jointIndex(leg, j)] = t[j];
    }
    // Trunk box bottom on the floor.
    const Vec3 ft = contactForce(pos_W.z() - 0.5 * model.trunk_size.z(), vel_W);
    trunk_touching = ft.z() > 0;
    f_body += ft;
    for (int i = 0; i < kNumJoints; ++i) {
      const int j = i % kJointsPerLeg;
      tau[i] = motorTorque(cmd, i, q[i], qd[i], model.tau_max[j]);
      // Joint stops at the robot's limits (stiff spring-damper).
      double stop = 0;
      if (q[i] > model.q_max[j]) stop = -300.0 * (q[i] - model.q_max[j]) - 3.0 * qd[i];
      if (q[i] < model.q_min[j]) stop = -300.0 * (q[i] - model.q_min[j]) - 3.0 * qd[i];
      const double qdd = (tau[i] + tau_ext[i] + stop - model.joint_damping * qd[i]) / opt.joint_inertia;
      qd[i] += h * qdd;
      q[i] += h * qd[i];
    }
    contact_force_W = f_body + Vec3(0, 0, model.mass * model.gravity);
    vel_W += h * f_body / model.mass;
    vel_W.y() = 0;
    pos_W += h * vel_W;
    time += h;
  }
};

TestRobotBridge::TestRobotBridge(const RobotModel& model, const TestBridgeOptions& options)
    : s_(std::make_unique<State>(model, options)) {
  State& s = *s_;
  if (options.start_lying) {
    for (int leg = 0; leg < kNumLegs; ++leg) {
      s.q[jointIndex(leg, 0)] = 0.0;
      s.q[jointIndex(leg, 1)] = -1.1;
      s.q[jointIndex(leg, 2)] = 2.7;
    }
    s.pos_W = Vec3(0, 0, 0.5 * model.trunk_size.z() + 0.005);
  } else {
    s.q = model.standJointVector();
    s.pos_W = Vec3(0, 0, model.standHeight());
  }
}

TestRobotBridge::~TestRobotBridge() = default;

bool TestRobotBridge::read(RobotSensors* out) {
  const State& s = *s_;
  if (s.read_fails) return false;
  out->time = s.time;
  out->q = s.q;
  out->qd = s.qd;
  out->tau_est = s.tau;
  out->orientation = s.force_orientation ? s.forced : Quat::Identity();
  out->gyro_B.setZero();
  // Specific force: what an accelerometer on the (level) trunk reads, zero in free fall.
  out->accel_B = s.accelerometer ? Vec3(s.contact_force_W / s.model.mass) : Vec3::Zero();
  out->has_body_position = true;
  out->pos_W = s.pos_W;
  out->vel_W = s.vel_W;
  out->motors_ok = s.motors_ok;
  if (s.sensor_nan) out->q[0] = std::numeric_limits<double>::quiet_NaN();
  return true;
}

void TestRobotBridge::write(const JointCommands& commands) { s_->cmd = commands; }

void TestRobotBridge::advance(double dt) {
  State& s = *s_;
  const int n = std::max(1, static_cast<int>(std::lround(dt / s.opt.physics_dt)));
  const double h = dt / n;
  for (int k = 0; k < n; ++k) s.step(h);
}

void TestRobotBridge::setReadFails(bool fails) { s_->read_fails = fails; }
void TestRobotBridge::setAccelerometer(bool present) { s_->accelerometer = present; }
void TestRobotBridge::setMotorsOk(bool ok) { s_->motors_ok = ok; }
void TestRobotBridge::setSensorNan(bool nan) { s_->sensor_nan = nan; }
void TestRobotBridge::forceOrientation(bool on, const Quat& q) {
  s_->force_orientation = on;
  s_->forced = q;
}
double TestRobotBridge::time() const { return s_->time; }
Vec3 TestRobotBridge::bodyPositionW() const { return s_->pos_W; }
Vec3 TestRobotBridge::bodyVelocityW() const { return s_->vel_W; }
int TestRobotBridge::feetInContact() const { return s_->contacts; }
bool TestRobotBridge::trunkTouching() const { return s_->trunk_touching; }
const JointVector& TestRobotBridge::jointPositions() const { return s_->q; }
const JointVector& TestRobotBridge::appliedTorques() const { return s_->tau; }
const JointCommands& TestRobotBridge::lastCommands() const { return s_->cmd; }

}  // namespace jump::fsm
