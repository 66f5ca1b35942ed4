#include "jump_fsm/state_estimator.h"

#include <algorithm>
#include <cmath>

namespace jump::fsm {

double tiltBetween(const Mat3& Ra, const Mat3& Rb) {
  // World vertical in each body frame: R^T e_z = third row of R.
  const Vec3 a = Ra.row(2).transpose();
  const Vec3 b = Rb.row(2).transpose();
  return std::acos(std::max(-1.0, std::min(1.0, a.dot(b))));
}

StateEstimator::StateEstimator(const RobotModel& model, const ControllerConfig& config)
    : model_(model), config_(config) {
  reset();
}

void StateEstimator::reset() {
  estimate_ = StateEstimate();
  for (auto& f : foot_force_W_) f.setZero();
  first_ = true;
}

void StateEstimator::update(const RobotSensors& s, const LegController& legs) {
  StateEstimate& e = estimate_;
  Quat q = s.orientation;
  if (q.coeffs().allFinite() && q.norm() > 1e-6) q.normalize();
  else q = Quat::Identity();
  e.orientation = q;
  const Mat3 R = q.toRotationMatrix();  // body -> world
  e.rBody = R.transpose();              // Cheetah-Software: world -> body
  // Continuous roll/pitch/yaw: unwrap each angle against the previous tick.
  const Vec3 rpy = rpyFromRotation(R);
  if (first_) {
    e.rpy = rpy;
  } else {
    for (int i = 0; i < 3; ++i) e.rpy[i] += std::remainder(rpy[i] - e.rpy[i], 2 * M_PI);
  }
  e.omegaBody = s.gyro_B;
  e.omegaWorld = R * s.gyro_B;
  e.aBody = s.accel_B;

  // Ground force on each foot from the joint torques: the motor torque tau holds a foot force
  // F_on_ground = J^-T tau (B); the ground pushes back with -F.
  double height_sum = 0;
  int height_n = 0;
  for (int leg = 0; leg < kNumLegs; ++leg) {
    const LegControllerData& d = legs.datas[leg];
    Vec3 f_B = Vec3::Zero();
    const Eigen::PartialPivLU<Mat3> lu(d.J.transpose());
    if (std::abs(d.J.determinant()) > 1e-6) f_B = -lu.solve(d.tauEstimate);
    if (!f_B.allFinite()) f_B.setZero();
    foot_force_W_[leg] = R * f_B;
    e.contactEstimate[leg] = std::min(1.0, std::max(0.0, foot_force_W_[leg].z() / config_.touchdown_force_threshold));
    if (e.contactEstimate[leg] >= 1.0) {
      const Vec3 foot_W = R * (model_.hipOffset(leg) + d.p);
      height_sum += -foot_W.z() + model_.foot_radius;
      ++height_n;
    }
  }

  has_position_ = s.has_body_position;
  if (s.has_body_position) {
    e.position = s.pos_W;
    e.vWorld = s.vel_W;
  } else {
    // Without a position source: CoM height from the legs in contact; horizontal position and velocity
    // unknown (zero).
    if (height_n > 0) e.position = Vec3(0, 0, height_sum / height_n);
    e.vWorld.setZero();
  }
  e.vBody = e.rBody * e.vWorld;
  first_ = false;
}

}  // namespace jump::fsm
