#include "jump_sim/mujoco_joint_plant.h"

#include <algorithm>
#include <cmath>

namespace jump::sim {

MujocoJointPlant::MujocoJointPlant(const RobotModel& robot, const SimConfig& config, const JumpTask* scene)
    : plant_(robot, config, scene), noise_rng_(config.noise_seed) {
  plant_.resetToStand();
  refresh();
}

void MujocoJointPlant::step(const JointVector& tau, double dt) {
  const int n = std::max(1, static_cast<int>(std::lround(dt / plant_.timestep())));
  for (int i = 0; i < n; ++i) {
    if (!plant_.step(tau)) break;
  }
  refresh();
  max_height_ = std::max(max_height_, state_.base_pos_W.z());
}

can::ImuSample MujocoJointPlant::imu() const {
  can::ImuSample s;
  s.orientation = state_.base_quat;
  s.gyro_B = measured_gyro_B_;
  s.accel_B = state_.accel_B;
  s.has_body_position = plant_.config().body_state_to_controller;
  s.pos_W = state_.base_pos_W;
  s.vel_W = state_.base_vel_W;
  return s;
}

void MujocoJointPlant::refresh() {
  plant_.state(&state_);
  const SimConfig& c = plant_.config();
  measured_q_ = state_.q;
  measured_qd_ = state_.qd;
  measured_gyro_B_ = state_.omega_B;
  for (double& v : measured_q_) v += c.joint_position_noise * normal_(noise_rng_);
  for (double& v : measured_qd_) v += c.joint_velocity_noise * normal_(noise_rng_);
  for (int i = 0; i < 3; ++i) measured_gyro_B_[i] += c.gyro_noise * normal_(noise_rng_);
}

}  // namespace jump::sim
