#pragma once
// State estimate from RobotSensors (Cheetah-Software StateEstimate names): orientation and rates from the
// IMU, position and velocity when the back end gives them (simulation, motion capture), else the CoM height
// from the legs of the feet in contact. Contact comes from the measured leg state: the ground force on each
// foot estimated from the joint torques, f_W = -R J^-T tau_est.
#include <array>

#include "jump/leg_types.h"
#include "jump/robot_bridge.h"
#include "jump/rotation.h"
#include "jump_fsm/controller_config.h"
#include "jump_fsm/leg_controller.h"

namespace jump::fsm {

class StateEstimator {
 public:
  StateEstimator(const RobotModel& model, const ControllerConfig& config);
  void reset();
  // Needs legs.updateData(sensors) first.
  void update(const RobotSensors& sensors, const LegController& legs);

  const StateEstimate& estimate() const { return estimate_; }
  // Estimated ground reaction force on each foot, world frame (N).
  const std::array<Vec3, kNumLegs>& footForceW() const { return foot_force_W_; }
  bool hasBodyPosition() const { return has_position_; }

 private:
  const RobotModel& model_;
  const ControllerConfig& config_;
  StateEstimate estimate_;
  std::array<Vec3, kNumLegs> foot_force_W_{};
  bool has_position_ = false;
  bool first_ = true;
};

// Angle between the world vertical as seen from two attitudes (tilt error, yaw ignored), rad in [0, pi].
double tiltBetween(const Mat3& R_W_B_a, const Mat3& R_W_B_b);

}  // namespace jump::fsm
