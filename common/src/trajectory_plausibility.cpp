#include "jump/trajectory_plausibility.h"

#include <cmath>
#include <cstdio>

namespace jump {
namespace {

// Column indices of the version-1 layout (trajectoryColumns()).
constexpr int kColPos = 6, kColRpy = 9, kColVel = 12, kColOmega = 15, kColQ = 18, kColQd = 30, kColTau = 42,
              kColForce = 54;

class Refusal {
 public:
  explicit Refusal(std::string* why) : why_(why) {}
  // Frame-level problem with a column and a value.
  bool column(int frame, double t, int col, double value, const char* unit, const char* limit) {
    char b[512];
    std::snprintf(b, sizeof b, "frame %d (t = %.4f s) column '%s' = %.6g %s: %s", frame, t,
                  trajectoryColumns()[col].c_str(), value, unit, limit);
    return set(b);
  }
  bool set(const char* text) {
    if (why_) *why_ = text;
    return false;
  }

 private:
  std::string* why_;
};

// Per joint (leg * 3 + joint): limits of the joint type, ab/ad mirrored for right legs (as for the CAN
// replies), widened by the margins.
struct JointBounds {
  double q_lo[kNumJoints], q_hi[kNumJoints], qd_max[kNumJoints], tau_max[kNumJoints];
  JointBounds(const RobotModel& model, const PlausibilityMargins& mg) {
    for (int m = 0; m < kNumJoints; ++m) {
      const int j = m % kJointsPerLeg, leg = m / kJointsPerLeg;
      double lo = model.q_min[j], hi = model.q_max[j];
      if (j == 0 && sideSign(leg) < 0) {
        lo = -model.q_max[j];
        hi = -model.q_min[j];
      }
      q_lo[m] = lo - mg.joint_angle_margin_rad;
      q_hi[m] = hi + mg.joint_angle_margin_rad;
      qd_max[m] = mg.joint_speed_factor * model.qd_max[j];
      tau_max[m] = mg.joint_torque_factor * model.tau_max[j];
    }
  }
};

// Each check returns false (with the refusal written) on the first implausible value of frame i.
bool bodyPlausible(const TrajectoryFrame& f, int i, const PlausibilityMargins& mg, Refusal& no) {
  char b[192];
  const double t = f.t;
  for (int a = 0; a < 3; ++a) {
    const double p = f.body_pos_W[a];
    if (a < 2 && !(std::abs(p) <= mg.max_horizontal_position_m)) {
      std::snprintf(b, sizeof b, "|x|, |y| beyond %g m of the start", mg.max_horizontal_position_m);
      return no.column(i, t, kColPos + a, p, "m", b);
    }
    if (a == 2 && !(p >= mg.min_height_m && p <= mg.max_height_m)) {
      std::snprintf(b, sizeof b, "CoM height outside [%g, %g] m", mg.min_height_m, mg.max_height_m);
      return no.column(i, t, kColPos + a, p, "m", b);
    }
    if (!(std::abs(f.body_rpy[a]) <= mg.max_attitude_rad)) {
      std::snprintf(b, sizeof b, "beyond +-%g rad (a flip turns 2 pi)", mg.max_attitude_rad);
      return no.column(i, t, kColRpy + a, f.body_rpy[a], "rad", b);
    }
  }
  if (!(f.body_vel_W.norm() <= mg.max_speed_mps)) {
    std::snprintf(b, sizeof b, "CoM speed %.6g m/s beyond %g m/s", f.body_vel_W.norm(), mg.max_speed_mps);
    int a = 0;
    f.body_vel_W.cwiseAbs().maxCoeff(&a);
    return no.column(i, t, kColVel + a, f.body_vel_W[a], "m/s", b);
  }
  if (!(f.body_omega_W.norm() <= mg.max_angular_speed_radps)) {
    std::snprintf(b, sizeof b, "angular speed %.6g rad/s beyond %g rad/s", f.body_omega_W.norm(),
                  mg.max_angular_speed_radps);
    int a = 0;
    f.body_omega_W.cwiseAbs().maxCoeff(&a);
    return no.column(i, t, kColOmega + a, f.body_omega_W[a], "rad/s", b);
  }
  return true;
}

bool jointsPlausible(const TrajectoryFrame& f, int i, const JointBounds& jb, const PlausibilityMargins& mg,
                     Refusal& no) {
  char b[192];
  const double t = f.t;
  for (int m = 0; m < kNumJoints; ++m) {
    if (!(f.q[m] >= jb.q_lo[m] && f.q[m] <= jb.q_hi[m])) {
      std::snprintf(b, sizeof b, "outside the joint limits widened by %g rad, [%.4g, %.4g] rad",
                    mg.joint_angle_margin_rad, jb.q_lo[m], jb.q_hi[m]);
      return no.column(i, t, kColQ + m, f.q[m], "rad", b);
    }
    if (!(std::abs(f.qd[m]) <= jb.qd_max[m])) {
      std::snprintf(b, sizeof b, "beyond %g x joint_speed_max (%.4g rad/s)", mg.joint_speed_factor, jb.qd_max[m]);
      return no.column(i, t, kColQd + m, f.qd[m], "rad/s", b);
    }
    if (!(std::abs(f.tau_ff[m]) <= jb.tau_max[m])) {
      std::snprintf(b, sizeof b, "beyond %g x joint_torque_max (%.4g Nm)", mg.joint_torque_factor, jb.tau_max[m]);
      return no.column(i, t, kColTau + m, f.tau_ff[m], "Nm", b);
    }
  }
  return true;
}

bool footForcesPlausible(const TrajectoryFrame& f, int i, double weight, const PlausibilityMargins& mg,
                         Refusal& no) {
  char b[192];
  const double t = f.t;
  const double f_max = mg.foot_force_weights * weight, f_pull = mg.pull_force_weights * weight,
               f_swing = mg.swing_force_weights * weight;
  for (int l = 0; l < kNumLegs; ++l) {
    const Vec3& force = f.foot_force_W[l];
    const double n = force.norm();
    int a = 0;
    force.cwiseAbs().maxCoeff(&a);
    if (!(n <= f_max)) {
      std::snprintf(b, sizeof b, "foot force |f| = %.6g N beyond %g x the robot's weight (%.4g N)", n,
                    mg.foot_force_weights, f_max);
      return no.column(i, t, kColForce + 3 * l + a, force[a], "N", b);
    }
    if (!(force.z() >= -f_pull)) {
      std::snprintf(b, sizeof b, "the ground cannot pull a foot (f_z below -%.4g N)", f_pull);
      return no.column(i, t, kColForce + 3 * l + 2, force.z(), "N", b);
    }
    if (f.contact[l] == 0 && !(n <= f_swing)) {
      std::snprintf(b, sizeof b, "|f| = %.6g N on a foot planned off the ground (at most %.4g N)", n, f_swing);
      return no.column(i, t, kColForce + 3 * l + a, force[a], "N", b);
    }
  }
  return true;
}

// The CoM's motion from the previous frame p to f agrees with the frames' own velocities.
bool velocityConsistent(const TrajectoryFrame& p, const TrajectoryFrame& f, int i, const PlausibilityMargins& mg,
                        Refusal& no) {
  char b[192];
  const double dt = f.t - p.t;
  if (!(dt > 0)) return true;
  for (int a = 0; a < 3; ++a) {
    const double fd = (f.body_pos_W[a] - p.body_pos_W[a]) / dt;
    const double mean = 0.5 * (f.body_vel_W[a] + p.body_vel_W[a]);
    if (!(std::abs(fd - mean) <= mg.velocity_consistency_mps)) {
      std::snprintf(b, sizeof b,
                    "the CoM moves at %.6g m/s from frame %d but the frames' velocities average %.6g m/s "
                    "(more than %g m/s apart)",
                    fd, i - 1, mean, mg.velocity_consistency_mps);
      return no.column(i, f.t, kColPos + a, f.body_pos_W[a], "m", b);
    }
  }
  return true;
}

}  // namespace

bool checkTrajectoryPlausible(const Trajectory& traj, const RobotModel& model, std::string* why,
                              const PlausibilityMargins& mg) {
  Refusal no(why);
  char b[192];
  const double rate = traj.info.frame_rate_hz;
  if (!(rate >= mg.min_frame_rate_hz && rate <= mg.max_frame_rate_hz)) {
    std::snprintf(b, sizeof b, "frame rate %.6g Hz is implausible: outside [%g, %g] Hz", rate, mg.min_frame_rate_hz,
                  mg.max_frame_rate_hz);
    return no.set(b);
  }
  if (traj.frames.empty()) return no.set("no frames");
  if (!(traj.duration() <= mg.max_duration_s)) {
    std::snprintf(b, sizeof b, "duration %.6g s is implausible: longer than %g s", traj.duration(), mg.max_duration_s);
    return no.set(b);
  }
  const double weight = model.mass * model.gravity;
  const JointBounds bounds(model, mg);
  for (size_t fi = 0; fi < traj.frames.size(); ++fi) {
    const TrajectoryFrame& f = traj.frames[fi];
    const int i = static_cast<int>(fi);
    if (!bodyPlausible(f, i, mg, no) || !jointsPlausible(f, i, bounds, mg, no) ||
        !footForcesPlausible(f, i, weight, mg, no))
      return false;
    // Up to the planned touchdown: frames after it are never played (the controller holds the touchdown frame)
    // and a landing's velocity may jump there.
    if (fi > 0 && f.t <= traj.info.touchdown_time + 1e-9 && !velocityConsistent(traj.frames[fi - 1], f, i, mg, no))
      return false;
  }
  if (why) why->clear();
  return true;
}

}  // namespace jump
