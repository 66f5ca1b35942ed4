#include "jump_sim/refinement.h"

#include <algorithm>
#include <cmath>

#include "jump/joint_energy.h"
#include "jump_sim/mujoco_plant.h"

namespace jump::sim {

Trajectory applyRefinement(const Trajectory& plan, const RefineParams& p) {
  Trajectory out = plan;
  if (plan.frames.empty()) return out;
  const double t_to = plan.info.takeoff_time, t_td = plan.info.touchdown_time;
  // Time map: stance [0, t_to] -> [0, t_to + shift], the rest shifted by `shift`.
  const double shift = std::clamp(p.takeoff_shift, -0.5 * t_to, 0.5 * t_to);
  const double stretch = t_to > 0 ? (t_to + shift) / t_to : 1.0;
  const double dt = 1.0 / plan.info.frame_rate_hz;
  const double t0 = plan.frames.front().t;
  const double new_end = plan.frames.back().t + shift;
  out.frames.clear();
  const long n = static_cast<long>(std::floor((new_end - t0) / dt + 1e-6)) + 1;
  for (long k = 0; k < n; ++k) {
    const double t = t0 + k * dt;
    const double src = t <= t0 + (t_to + shift) ? t0 + (t - t0) / stretch : t - shift;
    TrajectoryFrame f = plan.sample(src);
    f.t = t;
    if (t <= t0 + t_to + shift)
      for (int i = 0; i < kNumJoints; ++i) f.qd[i] /= stretch;  // the same path, at the new pace
    out.frames.push_back(f);
  }
  out.info.takeoff_time = t_to + shift;
  out.info.touchdown_time = t_td + shift;
  const double flight_start = out.info.takeoff_time, flight_end = out.info.touchdown_time;
  for (auto& f : out.frames) {
    double scale = 1.0;
    if (f.phase == JumpPhase::kFourFeet || f.phase == JumpPhase::kTwoFeet) scale *= 1.0 + p.push_scale;
    if (f.phase == JumpPhase::kTwoFeet) scale *= 1.0 + p.last_pair_scale;
    if (scale != 1.0)
      for (auto& tau : f.tau_ff) tau *= scale;
    if (p.push_lean != 0 && (f.phase == JumpPhase::kFourFeet || f.phase == JumpPhase::kTwoFeet))
      for (int leg = 0; leg < kNumLegs; ++leg) f.q[jointIndex(leg, kHip)] += p.push_lean;
    if (p.landing_hip != 0 && f.phase == JumpPhase::kFlight && flight_end > flight_start) {
      const double s = (f.t - flight_start) / (flight_end - flight_start);
      if (s > 0.6) {
        const double w = std::min(1.0, (s - 0.6) / 0.2);  // ramps in over 20 % of the flight
        for (int leg = 0; leg < kNumLegs; ++leg) f.q[jointIndex(leg, kHip)] += w * p.landing_hip;
      }
    }
  }
  return out;
}

void adoptRefinedTrajectory(const std::string& file, const Trajectory& refined, LibraryEntry* entry) {
  entry->file = file;
  entry->optimal_energy_cost = trajectoryEnergy(refined);
}

double refinementFitness(const JumpMetrics& m) {
  double f = m.landing_position_error_m / 0.10 + m.landing_orientation_error_rad / (10.0 * M_PI / 180.0);
  f += 2.0 * m.non_foot_contacts + (m.stood_after ? 0.0 : 3.0) + (m.jumped ? 0.0 : 5.0);
  if (!m.success) f += 10.0;
  return f;
}

RefineResult refineTrajectory(const RobotModel& robot, const SimConfig& config, const JumpTask& task,
                              const Trajectory& plan, const ControllerFactory& factory,
                              const RefineOptions& o) {
  MujocoPlant plant(robot, config, &task);
  RefineResult best;
  auto evaluate = [&](const RefineParams& p, JumpMetrics* metrics, Trajectory* traj) {
    *traj = applyRefinement(plan, p);
    auto controller = factory(task, *traj);
    RunOptions run = o.run;
    run.plan = traj;
    *metrics = runClosedLoop(plant, *controller, task, run);
    ++best.rollouts;
    return refinementFitness(*metrics);
  };
  best.fitness_before = evaluate(best.params, &best.before, &best.trajectory);
  best.after = best.before;
  best.fitness_after = best.fitness_before;
  if (best.before.success) return best;

  const JumpFamily fam = task.family;
  const bool sagittal = !isFrontal(fam) && fam != JumpFamily::kYawSpin;  // front/rear jumps, front/back flips
  const double ranges[5] = {o.push_scale_range, o.last_pair_scale_range, o.takeoff_shift_range,
                            o.landing_hip_range, sagittal ? o.push_lean_range : 0.0};
  auto param = [](RefineParams& p, int k) -> double& {
    switch (k) {
      case 0: return p.push_scale;
      case 1: return p.last_pair_scale;
      case 2: return p.takeoff_shift;
      case 3: return p.landing_hip;
      default: return p.push_lean;
    }
  };
  double step = 0.5;  // fraction of each range
  while (best.rollouts < o.max_rollouts && step > 0.06) {
    bool improved = false;
    for (int k = 0; k < 5 && best.rollouts < o.max_rollouts; ++k) {
      if (ranges[k] <= 0) continue;
      for (double dir : {+1.0, -1.0}) {
        if (best.rollouts >= o.max_rollouts) break;
        RefineParams p = best.params;
        double& v = param(p, k);
        v = std::clamp(v + dir * step * ranges[k], -ranges[k], ranges[k]);
        if (v == param(best.params, k)) continue;
        JumpMetrics m;
        Trajectory t;
        const double f = evaluate(p, &m, &t);
        if (f < best.fitness_after) {
          best.params = p;
          best.fitness_after = f;
          best.after = m;
          best.trajectory = t;
          improved = true;
          break;  // keep this direction's result, go on with the next parameter
        }
      }
    }
    if (!improved) step *= 0.5;
    if (best.after.success && !improved) break;
  }
  return best;
}

}  // namespace jump::sim
