#include "jump_sim/hop_trajectory.h"

#include <cmath>

#include "jump/interpolation.h"
#include "jump/leg_kinematics.h"

namespace jump::sim {

JumpTask hopTask(const HopSpec& spec) {
  JumpTask t = defaultTask(JumpFamily::kFrontJump);
  t.distance = spec.distance;
  return t;
}

Trajectory makeHopTrajectory(const RobotModel& robot, const HopSpec& spec) {
  const LegKinematics kin(robot);
  const double g = robot.gravity, m = robot.mass;
  const double T = spec.push_duration, vz = spec.lift_velocity;
  const double h0 = robot.standHeight();
  const double rise = 0.5 * vz * T;
  // Touchdown when B is back at the stand height (legs in the stand posture again).
  const double t_flight = (vz + std::sqrt(vz * vz + 2 * g * rise)) / g;
  const double vx = spec.distance / (0.5 * T + t_flight);
  const Vec3 a(vx / T, 0, vz / T);
  const JointVector q_stand = robot.standJointVector();
  std::array<Vec3, kNumLegs> foot_W;
  for (int leg = 0; leg < kNumLegs; ++leg) foot_W[leg] = Vec3(0, 0, h0) + kin.footInBody(leg, robot.standJointAngles(leg));

  Trajectory traj;
  traj.info.frame_rate_hz = 200.0;
  traj.info.takeoff_time = T;
  traj.info.touchdown_time = T + t_flight;
  const double dt = 1.0 / traj.info.frame_rate_hz;
  const double end = T + t_flight + 0.3;
  const int n = static_cast<int>(std::ceil(end / dt)) + 1;
  JointVector q_takeoff{};
  auto bodyAt = [&](double t, Vec3* p, Vec3* v) {
    if (t <= T) {
      *p = Vec3(0, 0, h0) + 0.5 * a * t * t;
      *v = a * t;
    } else if (t <= T + t_flight) {
      const double s = t - T;
      const Vec3 p0 = Vec3(0, 0, h0) + 0.5 * a * T * T, v0 = a * T;
      *p = p0 + v0 * s + 0.5 * s * s * Vec3(0, 0, -g);
      *v = v0 + s * Vec3(0, 0, -g);
    } else {
      *p = Vec3(spec.distance, 0, h0);
      *v = Vec3::Zero();
    }
  };
  auto jointsAt = [&](double t, const Vec3& p) {
    JointVector q{};
    if (t <= T) {
      for (int leg = 0; leg < kNumLegs; ++leg) {
        Vec3 ql;
        if (!kin.inverse(leg, foot_W[leg] - p, &ql)) ql = robot.standJointAngles(leg);
        for (int j = 0; j < 3; ++j) q[jointIndex(leg, j)] = ql[j];
      }
      return q;
    }
    const double s = smoothstep((t - T) / 0.12);
    for (int i = 0; i < kNumJoints; ++i) q[i] = lerp(q_takeoff[i], q_stand[i], s);
    return q;
  };
  {
    Vec3 p, v;
    bodyAt(T, &p, &v);
    q_takeoff = jointsAt(T, p);
  }
  for (int k = 0; k < n; ++k) {
    const double t = k * dt;
    TrajectoryFrame f;
    f.t = t;
    f.phase = t < T ? JumpPhase::kFourFeet : (t < T + t_flight ? JumpPhase::kFlight : JumpPhase::kLanding);
    const bool contact = f.phase != JumpPhase::kFlight;
    f.contact.fill(contact ? 1 : 0);
    bodyAt(t, &f.body_pos_W, &f.body_vel_W);
    f.q = jointsAt(t, f.body_pos_W);
    Vec3 p2, v2;
    const double h = 1e-4;
    bodyAt(t + h, &p2, &v2);
    const JointVector q2 = jointsAt(t + h, p2);
    for (int i = 0; i < kNumJoints; ++i) f.qd[i] = (q2[i] - f.q[i]) / h;
    if (t < T) {
      const Vec3 force = 0.25 * m * (a + Vec3(0, 0, g));  // ground on each foot, world = body axes
      for (int leg = 0; leg < kNumLegs; ++leg) {
        f.foot_force_W[leg] = force;
        const Vec3 ql = legJoints(f.q, leg);
        const Vec3 tau = -kin.jacobian(leg, ql).transpose() * force;
        for (int j = 0; j < 3; ++j) f.tau_ff[jointIndex(leg, j)] = tau[j];
      }
    } else if (f.phase == JumpPhase::kLanding) {
      const Vec3 force = 0.25 * m * Vec3(0, 0, g);
      for (int leg = 0; leg < kNumLegs; ++leg) {
        f.foot_force_W[leg] = force;
        const Vec3 ql = legJoints(f.q, leg);
        const Vec3 tau = -kin.jacobian(leg, ql).transpose() * force;
        for (int j = 0; j < 3; ++j) f.tau_ff[jointIndex(leg, j)] = tau[j];
      }
    }
    traj.frames.push_back(f);
  }
  return traj;
}

}  // namespace jump::sim
