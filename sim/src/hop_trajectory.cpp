#include "jump_sim/hop_trajectory.h"

#include <array>
#include <cmath>

#include "jump/interpolation.h"
#include "jump/leg_kinematics.h"

namespace jump::sim {

JumpTask hopTask(const HopSpec& spec) {
  JumpTask t = defaultTask(JumpFamily::kFrontJump);
  t.distance = spec.distance;
  return t;
}

namespace {

// The hop's body motion and joint angles as functions of time: a constant-acceleration push of four feet,
// a ballistic flight, then the stand at the target.
class HopProfile {
 public:
  HopProfile(const RobotModel& robot, const HopSpec& spec)
      : robot_(robot), kin_(robot), spec_(spec), g_(robot.gravity), T_(spec.push_duration),
        h0_(robot.standHeight()), q_stand_(robot.standJointVector()) {
    const double vz = spec.lift_velocity;
    const double rise = 0.5 * vz * T_;
    // Touchdown when B is back at the stand height (legs in the stand posture again).
    t_flight_ = (vz + std::sqrt(vz * vz + 2 * g_ * rise)) / g_;
    const double vx = spec.distance / (0.5 * T_ + t_flight_);
    a_ = Vec3(vx / T_, 0, vz / T_);
    for (int leg = 0; leg < kNumLegs; ++leg)
      foot_W_[leg] = Vec3(0, 0, h0_) + kin_.footInBody(leg, robot.standJointAngles(leg));
    Vec3 p, v;
    bodyAt(T_, &p, &v);
    q_takeoff_ = jointsAt(T_, p);
  }

  double pushDuration() const { return T_; }
  double flightDuration() const { return t_flight_; }

  TrajectoryFrame frameAt(double t) const {
    TrajectoryFrame f;
    f.t = t;
    f.phase = t < T_ ? JumpPhase::kFourFeet : (t < T_ + t_flight_ ? JumpPhase::kFlight : JumpPhase::kLanding);
    const bool contact = f.phase != JumpPhase::kFlight;
    f.contact.fill(contact ? 1 : 0);
    bodyAt(t, &f.body_pos_W, &f.body_vel_W);
    f.q = jointsAt(t, f.body_pos_W);
    Vec3 p2, v2;
    const double h = 1e-4;
    bodyAt(t + h, &p2, &v2);
    const JointVector q2 = jointsAt(t + h, p2);
    for (int i = 0; i < kNumJoints; ++i) f.qd[i] = (q2[i] - f.q[i]) / h;
    const double m = robot_.mass;
    if (t < T_) {
      setFootForces(0.25 * m * (a_ + Vec3(0, 0, g_)), &f);  // ground on each foot, world = body axes
    } else if (f.phase == JumpPhase::kLanding) {
      setFootForces(0.25 * m * Vec3(0, 0, g_), &f);
    }
    return f;
  }

 private:
  void bodyAt(double t, Vec3* p, Vec3* v) const {
    if (t <= T_) {
      *p = Vec3(0, 0, h0_) + 0.5 * a_ * t * t;
      *v = a_ * t;
    } else if (t <= T_ + t_flight_) {
      const double s = t - T_;
      const Vec3 p0 = Vec3(0, 0, h0_) + 0.5 * a_ * T_ * T_, v0 = a_ * T_;
      *p = p0 + v0 * s + 0.5 * s * s * Vec3(0, 0, -g_);
      *v = v0 + s * Vec3(0, 0, -g_);
    } else {
      *p = Vec3(spec_.distance, 0, h0_);
      *v = Vec3::Zero();
    }
  }

  // Planted feet through the push (inverse kinematics), then a 0.12 s blend from the take-off posture to the
  // stand.
  JointVector jointsAt(double t, const Vec3& p) const {
    JointVector q{};
    if (t <= T_) {
      for (int leg = 0; leg < kNumLegs; ++leg) {
        Vec3 ql;
        if (!kin_.inverse(leg, foot_W_[leg] - p, &ql)) ql = robot_.standJointAngles(leg);
        for (int j = 0; j < 3; ++j) q[jointIndex(leg, j)] = ql[j];
      }
      return q;
    }
    const double s = smoothstep((t - T_) / 0.12);
    for (int i = 0; i < kNumJoints; ++i) q[i] = lerp(q_takeoff_[i], q_stand_[i], s);
    return q;
  }

  // The same ground force on every foot and the feed-forward torques that produce it.
  void setFootForces(const Vec3& force, TrajectoryFrame* f) const {
    for (int leg = 0; leg < kNumLegs; ++leg) {
      f->foot_force_W[leg] = force;
      const Vec3 ql = legJoints(f->q, leg);
      const Vec3 tau = -kin_.jacobian(leg, ql).transpose() * force;
      for (int j = 0; j < 3; ++j) f->tau_ff[jointIndex(leg, j)] = tau[j];
    }
  }

  const RobotModel& robot_;
  const LegKinematics kin_;
  const HopSpec spec_;
  const double g_, T_, h0_;
  const JointVector q_stand_;
  double t_flight_ = 0;
  Vec3 a_ = Vec3::Zero();
  std::array<Vec3, kNumLegs> foot_W_{};
  JointVector q_takeoff_{};
};

}  // namespace

Trajectory makeHopTrajectory(const RobotModel& robot, const HopSpec& spec) {
  const HopProfile hop(robot, spec);
  const double T = hop.pushDuration(), t_flight = hop.flightDuration();
  Trajectory traj;
  traj.info.frame_rate_hz = 200.0;
  traj.info.takeoff_time = T;
  traj.info.touchdown_time = T + t_flight;
  const double dt = 1.0 / traj.info.frame_rate_hz;
  const double end = T + t_flight + 0.3;
  const int n = static_cast<int>(std::ceil(end / dt)) + 1;
  for (int k = 0; k < n; ++k) traj.frames.push_back(hop.frameAt(k * dt));
  return traj;
}

}  // namespace jump::sim
