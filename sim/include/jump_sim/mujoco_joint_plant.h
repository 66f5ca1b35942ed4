#pragma once
// The MuJoCo Mini Cheetah as the CAN motor emulator's plant (jump::can::JointPlant): joint torques in,
// joint state and body state out. Library jump_sim_can (sim + robot_interface), built with both.
//
// What the sensors report follows the judge (sim config), as the simulator's own bridge does: white Gaussian
// noise on the encoders' position and speed and on the gyro (one sample per plant step, seeded), and the body
// position and velocity on the IMU channel only when `body_state_to_controller` is set (motion capture).
#include <random>

#include "jump/jump_task.h"
#include "jump/robot_model.h"
#include "jump_can/motor_emulator.h"
#include "jump_sim/mujoco_plant.h"
#include "jump_sim/sim_config.h"

namespace jump::sim {

class MujocoJointPlant : public can::JointPlant {
 public:
  // Standing at the origin in the scene of `scene` (null: flat ground).
  MujocoJointPlant(const RobotModel& robot, const SimConfig& config, const JumpTask* scene);

  void step(const JointVector& tau, double dt) override;
  JointVector q() const override { return state_.q; }
  JointVector qd() const override { return state_.qd; }
  JointVector measuredQ() const override { return measured_q_; }
  JointVector measuredQd() const override { return measured_qd_; }
  can::ImuSample imu() const override;
  double time() const override { return state_.time; }

  double timestep() const { return plant_.timestep(); }
  double maxHeight() const { return max_height_; }  // m, highest B seen at the end of a step
  const MujocoPlant& plant() const { return plant_; }

 private:
  void refresh();

  MujocoPlant plant_;
  PlantState state_;
  JointVector measured_q_{}, measured_qd_{};
  Vec3 measured_gyro_B_ = Vec3::Zero();
  std::mt19937 noise_rng_;
  std::normal_distribution<double> normal_{0.0, 1.0};
  double max_height_ = 0;
};

}  // namespace jump::sim
