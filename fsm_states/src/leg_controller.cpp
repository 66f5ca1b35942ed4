#include "jump_fsm/leg_controller.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace jump::fsm {
namespace {
bool finite3(const Vec3& v) { return std::isfinite(v.x()) && std::isfinite(v.y()) && std::isfinite(v.z()); }
double clampTo(double v, double lo, double hi) { return std::min(hi, std::max(lo, v)); }
}  // namespace

LegController::LegController(const RobotModel& model, const ControllerConfig& config)
    : model_(model), config_(config), kin_(model) {
  zeroCommand();
  // Not finite: the first reading seeds the low-pass (Eigen leaves a default Vec3 uninitialised).
  for (Vec3& v : qdFiltered) v.setConstant(std::numeric_limits<double>::quiet_NaN());
}

void LegController::updateData(const RobotSensors& s) {
  // Low-pass of the joint speeds for "is it still" checks: encoder-differenced speeds are noisy, and an
  // instantaneous threshold on 12 noisy joints refuses forever (MuJoCo, 0.6 rad/s noise: never standing).
  const double dt = 1.0 / config_.control_rate_hz, tc = config_.joint_speed_filter_time_constant;
  const double alpha = dt / (tc + dt);
  for (int leg = 0; leg < kNumLegs; ++leg) {
    LegControllerData& d = datas[leg];
    for (int j = 0; j < kJointsPerLeg; ++j) {
      d.q[j] = s.q[jointIndex(leg, j)];
      d.qd[j] = s.qd[jointIndex(leg, j)];
      d.tauEstimate[j] = s.tau_est[jointIndex(leg, j)];
      double& f = qdFiltered[leg][j];
      f = std::isfinite(f) ? f + alpha * (d.qd[j] - f) : d.qd[j];  // a NaN reading passes once, then restarts
    }
    d.J = kin_.jacobian(leg, d.q);
    d.p = kin_.footInHipFrame(leg, d.q);
    d.v = d.J * d.qd;
  }
}

void LegController::zeroCommand() {
  for (auto& c : commands) c.zero();
}

Vec3 LegController::torqueForFootForce(int leg, const Vec3& force_on_ground_B) const {
  return datas[leg].J.transpose() * force_on_ground_B;
}

bool LegController::updateCommand(JointCommands* out) const {
  const double m = config_.joint_limit_margin;
  for (int leg = 0; leg < kNumLegs; ++leg) {
    const LegControllerCommand& c = commands[leg];
    const LegControllerData& d = datas[leg];
    // Cartesian terms become joint torque: J^T (f_ff + Kp_c (p_des - p) + Kd_c (v_des - v)).
    const Vec3 f = c.forceFeedForward + c.kpCartesian * (c.pDes - d.p) + c.kdCartesian * (c.vDes - d.v);
    const Vec3 tau = c.tauFeedForward + d.J.transpose() * f;
    if (!finite3(tau) || !finite3(c.qDes) || !finite3(c.qdDes) || !c.kpJoint.allFinite() || !c.kdJoint.allFinite()) {
      writeDamping(out);
      return false;
    }
    for (int j = 0; j < kJointsPerLeg; ++j) {
      const int i = jointIndex(leg, j);
      out->q_des[i] = clampTo(c.qDes[j], model_.q_min[j] + m, model_.q_max[j] - m);
      out->qd_des[i] = clampTo(c.qdDes[j], -model_.qd_max[j], model_.qd_max[j]);
      out->kp[i] = clampTo(c.kpJoint(j, j), 0.0, config_.max_kp[j]);
      out->kd[i] = clampTo(c.kdJoint(j, j), 0.0, config_.max_kd[j]);
      out->tau_ff[i] = clampTo(tau[j], -model_.tau_max[j], model_.tau_max[j]);
    }
  }
  return true;
}

void LegController::writeDamping(JointCommands* out) const {
  for (int leg = 0; leg < kNumLegs; ++leg) {
    for (int j = 0; j < kJointsPerLeg; ++j) {
      const int i = jointIndex(leg, j);
      const double q = datas[leg].q[j];
      out->q_des[i] = std::isfinite(q) ? clampTo(q, model_.q_min[j], model_.q_max[j]) : 0.0;
      out->qd_des[i] = 0.0;
      out->kp[i] = 0.0;
      out->kd[i] = config_.damping_kd;
      out->tau_ff[i] = 0.0;
    }
  }
}

}  // namespace jump::fsm
