#pragma once
// Plausibility of a trajectory against the robot it is meant for. The reader (decodeTrajectory) checks the
// file's structure, checksum and finiteness; a file can pass all of that and still be wrong or hostile (a
// feed-forward torque of 1e211 Nm with a valid CRC). This check refuses values outside what the robot model
// allows, with margins: it needs a RobotModel, so it lives apart from the reader, which stays usable without
// one. Called by TrajectoryLibrary::load(dir, model, report) and by the controller before it accepts a
// selected entry (JumpController::requestJump). Margins and their reasons: docs/file-formats.md.
#include <string>

#include "jump/robot_model.h"
#include "jump/trajectory.h"

namespace jump {

struct PlausibilityMargins {
  double joint_angle_margin_rad = 0.1;  // beyond joint_position_min/max (the planner plans to the limits)
  double joint_speed_factor = 1.5;      // x joint_speed_max
  double joint_torque_factor = 1.5;     // x joint_torque_max (the feed-forward torque of a frame)
  double foot_force_weights = 3.0;      // |f| of one foot <= this x mass x gravity
  double pull_force_weights = 0.01;     // the ground pushes: f_z >= -this x m g
  double swing_force_weights = 0.1;     // a foot planned off the ground carries |f| <= this x m g
  double max_horizontal_position_m = 5.0;  // |x|, |y| of the CoM from the jump's start
  double min_height_m = 0.0;            // CoM z (world, ground at 0): below the ground cannot be
  double max_height_m = 2.0;
  double max_attitude_rad = 7.2831853071795862;  // |roll|, |pitch|, |yaw|: a flip reaches 2 pi, plus 1 rad
  double max_speed_mps = 10.0;          // |CoM velocity|
  double max_angular_speed_radps = 50.0;  // |angular velocity|
  // The CoM velocity must match the frames' positions: |dp/dt - mean v| of each interval.
  double velocity_consistency_mps = 0.5;
  double min_frame_rate_hz = 20.0;
  double max_frame_rate_hz = 10000.0;
  double max_duration_s = 10.0;
};

// True when every frame is plausible for `model`; else false with *why (may be null) naming the frame, its
// time, the column (trajectoryColumns() names), the value and the limit. No heap allocation when it passes.
bool checkTrajectoryPlausible(const Trajectory& trajectory, const RobotModel& model, std::string* why,
                              const PlausibilityMargins& margins = PlausibilityMargins());

}  // namespace jump
