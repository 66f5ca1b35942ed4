#include "jump_fsm/synthetic_jump.h"

#include <cmath>
#include <filesystem>
#include <stdexcept>

#include "jump/interpolation.h"
#include "jump/leg_kinematics.h"
#include "jump/library_index.h"

namespace jump::fsm {

Trajectory makeSyntheticHop(const RobotModel& model, const SyntheticHopOptions& o) {
  const LegKinematics kin(model);
  const double g = model.gravity, m = model.mass;
  const double z0 = model.standHeight();
  const double Tp = o.push_duration;
  const double az = 2.0 * o.push_extension / (Tp * Tp);
  const double vz = az * Tp;
  // Flight from z0 + e up and back down to z0: e + vz t - g t^2 / 2 = 0.
  const double e = o.push_extension;
  const double Tf = (vz + std::sqrt(vz * vz + 2.0 * g * e)) / g;
  const double ax = o.forward_distance / (0.5 * Tp * Tp + Tp * Tf);
  const double vx = ax * Tp;
  const double dt = 1.0 / o.frame_rate_hz;
  const double T_end = Tp + Tf + o.after_touchdown;
  const int n = static_cast<int>(std::floor(T_end / dt + 1e-9)) + 1;

  // Feet stay where they stand during the push (world), trunk level.
  std::array<Vec3, kNumLegs> foot_W;
  for (int leg = 0; leg < kNumLegs; ++leg) foot_W[leg] = Vec3(0, 0, z0) + kin.footInBody(leg, model.standJointAngles(leg));

  Trajectory traj;
  traj.info.frame_rate_hz = o.frame_rate_hz;
  traj.info.takeoff_time = Tp;
  traj.info.touchdown_time = Tp + Tf;
  JointVector q_takeoff{};
  for (int k = 0; k < n; ++k) {
    const double t = k * dt;
    TrajectoryFrame f;
    for (auto& v : f.foot_force_W) v.setZero();
    f.t = t;
    if (t < Tp) {
      f.phase = JumpPhase::kFourFeet;
      f.contact = {1, 1, 1, 1};
      f.body_pos_W = Vec3(0.5 * ax * t * t, 0, z0 + 0.5 * az * t * t);
      f.body_vel_W = Vec3(ax * t, 0, az * t);
      const Vec3 grf = m * Vec3(ax, 0, az + g) / kNumLegs;  // ground force on each foot
      for (int leg = 0; leg < kNumLegs; ++leg) {
        Vec3 q;
        if (!kin.inverse(leg, foot_W[leg] - f.body_pos_W, &q)) throw std::runtime_error("synthetic hop out of reach");
        const Mat3 J = kin.jacobian(leg, q);
        const Vec3 qd = J.inverse() * (-f.body_vel_W);
        const Vec3 tau = J.transpose() * (-grf);
        for (int j = 0; j < 3; ++j) {
          f.q[jointIndex(leg, j)] = q[j];
          f.qd[jointIndex(leg, j)] = qd[j];
          f.tau_ff[jointIndex(leg, j)] = tau[j];
        }
        f.foot_force_W[leg] = grf;
      }
      q_takeoff = f.q;
    } else {
      const double tf = std::min(t - Tp, Tf);
      f.phase = t < Tp + Tf ? JumpPhase::kFlight : JumpPhase::kLanding;
      f.contact = t < Tp + Tf ? std::array<uint8_t, kNumLegs>{0, 0, 0, 0} : std::array<uint8_t, kNumLegs>{1, 1, 1, 1};
      const double xt = 0.5 * ax * Tp * Tp;
      f.body_pos_W = Vec3(xt + vx * tf, 0, z0 + e + vz * tf - 0.5 * g * tf * tf);
      f.body_vel_W = t < Tp + Tf ? Vec3(vx, 0, vz - g * tf) : Vec3::Zero();
      // Swing back to the stand over the first 60% of the flight.
      const double T_swing = 0.6 * Tf;
      const double s = smootherstep((t - Tp) / T_swing), ds = smootherstepDerivative((t - Tp) / T_swing) / T_swing;
      const JointVector q_stand = model.standJointVector();
      for (int i = 0; i < kNumJoints; ++i) {
        f.q[i] = lerp(q_takeoff[i], q_stand[i], s);
        f.qd[i] = (q_stand[i] - q_takeoff[i]) * ds;
      }
    }
    traj.frames.push_back(f);
  }
  // Take-off is the first flight frame's time, so frames at t < takeoff push.
  return traj;
}

namespace {
double energyOf(const Trajectory& t) {
  double e = 0;
  const double dt = 1.0 / t.info.frame_rate_hz;
  for (const auto& f : t.frames)
    for (int i = 0; i < kNumJoints; ++i) e += std::abs(f.tau_ff[i] * f.qd[i]) * dt;
  return e;
}

LibraryEntry entryFor(const RobotModel& model, double d, const Trajectory& t) {
  LibraryEntry e;
  e.id = "synthetic_front_" + std::to_string(static_cast<int>(std::lround(d * 100)));
  e.task = defaultTask(JumpFamily::kFrontJump);
  e.task.distance = d;
  e.file = e.id + ".traj";
  e.feasible = true;
  e.pos_d = e.task.targetPosition(model);
  e.rpy_d = Vec3::Zero();
  e.optimal_energy_cost = energyOf(t);
  e.optimal_3phase_time = Vec3(t.info.takeoff_time, 0.0, t.info.touchdown_time - t.info.takeoff_time);
  e.solver = "synthetic";
  return e;
}
}  // namespace

TrajectoryLibrary makeSyntheticLibrary(const RobotModel& model, const std::vector<double>& distances) {
  std::vector<LibraryEntry> entries;
  std::vector<Trajectory> trajs;
  for (double d : distances) {
    SyntheticHopOptions o;
    o.forward_distance = d;
    trajs.push_back(makeSyntheticHop(model, o));
    entries.push_back(entryFor(model, d, trajs.back()));
  }
  return TrajectoryLibrary::fromEntries(std::move(entries), std::move(trajs));
}

void writeSyntheticLibrary(const RobotModel& model, const std::string& dir, const std::vector<double>& distances) {
  std::filesystem::create_directories(dir);
  LibraryIndex index;
  index.robot = model.name;
  for (double d : distances) {
    SyntheticHopOptions o;
    o.forward_distance = d;
    const Trajectory t = makeSyntheticHop(model, o);
    LibraryEntry e = entryFor(model, d, t);
    writeTrajectory(dir + "/" + e.file, t);
    index.entries.push_back(e);
  }
  index.sortByEnergy();
  writeLibraryIndex(dir + "/index.yaml", index);
}

}  // namespace jump::fsm
