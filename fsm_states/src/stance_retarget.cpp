#include "jump_fsm/stance_retarget.h"

#include <cmath>

#include "jump_fsm/state_estimator.h"

namespace jump::fsm {

void StanceRetarget::capture(const LegKinematics& kin, const JointVector& q_meas, const Mat3& R_tilt,
                             const TrajectoryFrame& first, const JointVector& q_footprint) {
  const Mat3 R_first = rotationFromRpy(first.body_rpy);
  for (int leg = 0; leg < kNumLegs; ++leg) {
    foot_W_[leg] = first.body_pos_W + R_tilt * kin.footInBody(leg, legJoints(q_meas, leg));
    plan_foot_W_[leg] = first.body_pos_W + R_first * kin.footInBody(leg, legJoints(q_footprint, leg));
    offset_q_[leg].setZero();
    lift_t_[leg] = -1;
  }
}

namespace {
// A planted foot at foot_W seen from the planned body pose: the joints, their speeds (foot still in W:
// d/dt R^T (f - p) = -R^T v - omega_B x foot_B) and the Jacobian. False when out of reach or singular.
bool plantedLeg(const LegKinematics& kin, int leg, const Vec3& foot_W, const TrajectoryFrame& ref, const Mat3& R,
                const Vec3& omega_B, Vec3* q, Vec3* qd, Mat3* J) {
  const Vec3 foot_B = R.transpose() * (foot_W - ref.body_pos_W);
  LegPoints pts;
  double excess = 0;
  if (!kin.inverse(leg, foot_B, q, &pts, &excess) || std::abs(pts.J.determinant()) < 1e-6) return false;
  *qd = pts.J.inverse() * (-R.transpose() * ref.body_vel_W - omega_B.cross(foot_B));
  *J = pts.J;
  return true;
}
}  // namespace

void StanceRetarget::apply(const LegKinematics& kin, double t, TrajectoryFrame* ref) {
  const Mat3 R = rotationFromRpy(ref->body_rpy);  // B -> W, planned
  const Vec3 omega_B = R.transpose() * ref->body_omega_W;
  for (int leg = 0; leg < kNumLegs; ++leg) {
    const Vec3 q_plan = legJoints(ref->q, leg), qd_plan = legJoints(ref->qd, leg);
    if (ref->contact[leg] == 0 && lift_t_[leg] < 0) lift_t_[leg] = t;
    if (lift_t_[leg] >= 0) {  // planned swing or flight: the correction fades
      const double w = std::exp(-(t - lift_t_[leg]) / release_time_);
      setLegJoints(&ref->q, leg, q_plan + w * offset_q_[leg]);
      setLegJoints(&ref->qd, leg, qd_plan - (w / release_time_) * offset_q_[leg]);
      continue;
    }
    // The correction is the difference between the measured and the planned foot, both seen from the planned
    // body pose, so whatever the plan adds to its own kinematics (a refinement's push lean) stays.
    Vec3 q_m, qd_m, q_p, qd_p;
    Mat3 J_m, J_p;
    if (!plantedLeg(kin, leg, foot_W_[leg], *ref, R, omega_B, &q_m, &qd_m, &J_m) ||
        !plantedLeg(kin, leg, plan_foot_W_[leg], *ref, R, omega_B, &q_p, &qd_p, &J_p)) {
      setLegJoints(&ref->q, leg, q_plan + offset_q_[leg]);
      continue;
    }
    offset_q_[leg] = q_m - q_p;
    setLegJoints(&ref->q, leg, q_plan + offset_q_[leg]);
    setLegJoints(&ref->qd, leg, qd_plan + (qd_m - qd_p));
    // The same planned force on the ground (-GRF, B) through the measured foot's Jacobian.
    const Vec3 force_on_ground_B = -(R.transpose() * ref->foot_force_W[leg]);
    setLegJoints(&ref->tau_ff, leg, legJoints(ref->tau_ff, leg) + (J_m - J_p).transpose() * force_on_ground_B);
  }
}

}  // namespace jump::fsm
