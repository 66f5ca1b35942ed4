// The planned jump as controller reference frames: body state, contacts, 12 joints' q, qd, tau_ff and the
// per-foot GRFs in W, at the configured frame rate up to the planned touchdown.
#include <cmath>

#include "formulation/plan_outputs.h"

namespace jump::planner {

Trajectory buildTrajectory(const TaskSetup& setup, const DecodedPlan& plan) {
  Trajectory traj;
  const double rate = setup.config->frame_rate_hz;
  traj.info.frame_rate_hz = rate;
  traj.info.takeoff_time = plan.T2;
  traj.info.touchdown_time = plan.T3;
  std::vector<double> times;
  const int n = static_cast<int>(std::floor(plan.T3 * rate + 1e-9));
  for (int k = 0; k <= n; ++k) times.push_back(k / rate);
  if (plan.T3 - times.back() > 1e-9) times.push_back(plan.T3);
  std::vector<Sample> samples;
  rollout(setup, plan, times, &samples);
  traj.frames.reserve(samples.size());
  for (const Sample& s : samples) {
    TrajectoryFrame f;
    f.t = s.t;
    f.phase = s.phase;
    f.contact = s.contact;
    f.body_pos_W = bodyPosition(setup, s.body);
    if (setup.kind == ModelKind::kSagittal) f.body_rpy = Vec3(0, s.body.theta, 0);
    else if (setup.kind == ModelKind::kFrontal) f.body_rpy = Vec3(s.body.theta, 0, 0);
    else f.body_rpy = Vec3(0, 0, s.body.theta);
    f.body_vel_W = s.body.du * setup.axis_u_W + Vec3(0, 0, s.body.dz);
    if (!setup.planar()) f.body_vel_W = Vec3(0, 0, s.body.dz);
    f.body_omega_W = s.body.dtheta * setup.normal_W;
    for (int leg = 0; leg < kNumLegs; ++leg) {
      for (int j = 0; j < kJointsPerLeg; ++j) {
        f.q[jointIndex(leg, j)] = s.q[leg][j];
        f.qd[jointIndex(leg, j)] = s.qd[leg][j];
        f.tau_ff[jointIndex(leg, j)] = s.tau[leg][j];
      }
      f.foot_force_W[leg] = s.force_W[leg];
    }
    traj.frames.push_back(f);
  }
  return traj;
}

}  // namespace jump::planner
