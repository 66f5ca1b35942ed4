#pragma once
// Controller parameters, read once from YAML (config/controller/controller.yaml) and validated: a missing
// or invalid field is collected and the load fails once with the whole list (ConfigError).
// Durations in seconds, gains per joint type (ab/ad, hip, knee) applied to every leg.
#include <string>

#include "jump/types.h"
#include "jump_fsm/stance_feedback.h"
#include "jump_fsm/task_profile.h"

namespace jump::fsm {

struct PdGains {
  Vec3 kp = Vec3::Zero();  // Nm/rad
  Vec3 kd = Vec3::Zero();  // Nm s/rad
};

struct ControllerConfig {
  // Loop.
  double control_rate_hz = 1000.0;  // 1 kHz default; 500 Hz works the same (all durations in s)

  // Passive / Damping (e-stop).
  double damping_kd = 1.0;  // Nm s/rad, joint damping in the Damping state (kp = 0, tau_ff = 0)

  // StandUp: from wherever the legs are to the stand over a smooth ramp.
  double stand_up_duration = 1.0;  // s
  PdGains stand_up_gains;
  // BalanceStand: joint PD to the stand with a small CoM height/attitude correction.
  PdGains stand_gains;
  double stand_height_gain = 0.5;    // m of foot shift per m of CoM height error (stance correction)
  double stand_attitude_gain = 0.3;  // m of foot height shift per rad of roll/pitch error

  // Standing check (gate for a jump and for leaving the jump state).
  double standing_max_joint_error = 0.15;  // rad, |q - q_stand| per joint
  double standing_max_joint_speed = 1.0;   // rad/s, of the low-passed joint speed
  double joint_speed_filter_time_constant = 0.02;  // s, low-pass of the joint speeds the standing check reads
  double standing_max_tilt = 0.15;         // rad, roll and pitch
  double standing_min_time = 0.2;          // s quiet in BalanceStand before a jump is accepted

  // Jump state.
  double blend_duration = 0.3;             // s, stand -> first frame
  PdGains jump_stance_gains;               // during the planned push (Eq. 15)
  // Planted legs' references from the feet measured at the jump's start instead of the plan's footprint
  // (StanceRetarget); after a foot's planned lift-off the correction fades with this time constant.
  bool stance_from_measured_feet = true;
  double stance_offset_release_time = 0.05;  // s
  // Trunk feedback during the push from the IMU and leg odometry (stance_feedback.h); all gains 0 = off.
  StanceFeedbackGains stance_feedback;
  PdGains flight_gains;                    // tuck and untuck
  PdGains landing_gains;                   // after touchdown (paper IV-C: kp diag(25,45,45), kd diag(1.5,2.5,2.5))
  double landing_gains_scale = 1.0;        // multiplies landing_gains (docs/controller.md)
  double tuck_ramp_duration = 0.08;        // s, take-off posture -> tuck
  // Tuck per joint type, front and rear legs (ab/ad as for a left leg), for the profiles without use_plan_flight.
  Vec3 tuck_front_q = Vec3(0.0, -1.2, 2.6);
  Vec3 tuck_rear_q = Vec3(0.0, 0.4, 2.6);
  double untuck_lead_time = 0.15;          // s before the planned touchdown
  double untuck_duration = 0.08;           // s, tuck -> landing posture
  // Height and vertical speed for the measured-fall flight clock (TaskProfile::flight_clock_from_measured_fall):
  // the back end's body position when it has one, else (or always, with this flag) leg odometry: B's height and
  // velocity from the planted legs (joint angles and speeds, IMU attitude and rate) at the take-off, propagated
  // ballistically.
  bool flight_clock_from_leg_odometry_only = false;
  // s: the odometry's take-off estimate is the plan plus a line fitted through the measured-minus-planned
  // residuals of the push's last leg_odometry_fit_window (takeoff_odometry.h); 0: the last raw sample.
  double leg_odometry_fit_window = 0.03;
  // Landing posture: hips relative to the stand, knee angle, foot placement from measured velocity.
  double landing_front_hip_offset = 0.3;   // rad added to the stand hip (positive: foot forward)
  double landing_rear_hip_offset = -0.2;   // rad
  double landing_knee = 1.2;               // rad (straighter than the stand's 1.6)
  double landing_capture_gain = 1.0;       // x sqrt(h/g): capture-point reach the footprint must cover (0 = off)
  double landing_capture_reach_factor = 1.0;  // the footprint's reach counts this much (leg compliance adds reach)
  double landing_velocity_gain = 0.0;      // m of foot shift per m/s of body velocity (direction of travel)
  double landing_max_foot_shift = 0.10;    // m, bound on that shift
  // m beyond the foot radius: a shifted foot stays this far from the face of a ground obstacle it was planned
  // beside (landing_clearance.h)
  double landing_obstacle_clearance = 0.04;
  double landing_max_attitude_compensation = 0.7;  // rad, largest tilt the posture is rotated for
  // Landing posture with the feet at the stand footprint (feet under the hips, lowered by
  // landing_foot_extension), instead of the hip offsets and knee above: a footprint that the stand after the
  // landing keeps, so no foot has to slide to reach the stand.
  bool landing_feet_at_stand_footprint = false;
  double landing_foot_extension = 0.04;    // m the feet reach below the stand's foot height (stroke to absorb)
  // The flight and landing choices per task class (task_profile.h), indexed by TaskClass. Defaults: every
  // class the plain jump's profile, the flips without the plan's flight.
  TaskProfiles task_profiles = defaultTaskProfiles();
  const TaskProfile& profile(TaskClass task_class) const { return task_profiles[static_cast<int>(task_class)]; }
  TaskProfile& profile(TaskClass task_class) { return task_profiles[static_cast<int>(task_class)]; }
  // Body impedance landing: after touchdown the feet stay where they landed (world) and the joint targets come
  // from the IK of a body trajectory that starts at the touchdown state (position, velocity, attitude,
  // rotation rate) and settles critically damped onto the stand over the landed footprint, level. false: the
  // joint-space landing posture decaying into the stand joints.
  bool landing_body_tracking = false;
  double landing_body_settle_rate = 8.0;      // 1/s, horizontal (critically damped: braking from v takes ~2/rate)
  double landing_body_settle_rate_z = 12.0;   // 1/s, vertical
  double landing_rotation_settle_rate = 10.0; // 1/s, roll and pitch back to level
  // Touchdown detection from the measured leg state.
  double touchdown_force_threshold = 20.0;   // N, estimated vertical foot force (from tau_est, J^-T)
  double touchdown_knee_deflection = 0.15;   // rad, knee pushed past its command (second cue)
  double touchdown_min_specific_force = 4.0; // m/s^2, IMU reading that confirms an impact (0: no accelerometer,
                                             // cues then arm only after the untuck)
  double touchdown_min_flight_time = 0.05;   // s after take-off before contact counts
  double touchdown_arm_joint_speed = 4.0;    // rad/s: cues arm once every joint is slower (legs caught up)
  double touchdown_arm_timeout = 0.04;       // s after the untuck ramp: arm anyway
  double touchdown_confirm_time = 0.002;     // s a cue must persist
  double touchdown_late_timeout = 0.25;      // s after the planned touchdown: assume contact
  // Landing (Eq. 16 low-pass) and settle.
  double landing_filter_time_constant = 0.05;  // s, t in alpha = exp(-Ts / t)
  double landing_stiffness_ramp_time = 0.0;    // s over which landing kp ramps up from the initial fraction (0 = off)
  double landing_initial_stiffness = 1.0;      // fraction of landing kp at touchdown
  double landing_stand_blend_duration = 0.4;   // s, landing posture -> stand (the filter's input)
  double settle_duration = 0.5;                // s after touchdown before the stand check may hand over
  double settle_timeout = 3.0;                 // s after touchdown: not standing by then -> Damping

  // Library selection.
  double selector_tolerance = 1.0;  // normalised feature distance
  // Accuracy band (jump::SelectorOptions): entries this close to the task in every feature count as the
  // requested jump and the least energy among them wins; else the nearest within selector_tolerance.
  double selector_accuracy_distance = 0.02;            // m, landing distance
  double selector_accuracy_rotation = 0.034906585039886591;  // rad (2 deg)
  double selector_accuracy_height = 0.01;              // m, landing height and obstacle heights
  double selector_accuracy_position = 0.02;            // m, obstacle extents and desk edge
  bool allow_uncertified = true;    // false: refuse entries the simulator has not certified
  // With allow_uncertified false: refuse certified entries whose randomized certification lands in fewer than
  // this fraction of its rollouts (CertificationRecord::success_rate; a nominal-only certificate counts its one
  // run). In [0, 1].
  double min_success_rate = 0.95;

  // Jump command validation (besides jump::validateTask).
  double max_command_distance = 1.5;   // m, |distance|
  double max_command_rotation = 7.0;   // rad, |rotation|
  double max_landing_height = 0.5;     // m

  // Safety.
  double max_tilt_outside_rotation = 0.8;  // rad, roll/pitch limit when no rotation is planned
  double max_rotation_error_landing = 1.2; // rad, |measured - planned| attitude limit at landing/settle
  double max_attitude_error_stance = 0.5;  // rad, attitude error vs the plan during blend and push
  double joint_limit_margin = 0.0;         // rad, q_des clamped to [q_min + m, q_max - m]
  double max_joint_speed_factor = 1.5;     // measured |qd| > factor * qd_max -> Damping
  // Joint-frame gain limits per joint type [ab/ad, hip, knee]: the command clamp, and every configured gain
  // must lie within them. They are what the motors apply (jump_ctrl --backend can checks them against the
  // motor models of config/robot_interface/can.yaml), so the simulator never sees a gain the robot cannot.
  Vec3 max_kp = Vec3(500.0, 500.0, 1209.0);  // Nm/rad
  Vec3 max_kd = Vec3(5.0, 5.0, 12.0);        // Nm s/rad
};

// Reads and validates; throws jump::ConfigError listing every problem.
ControllerConfig loadControllerConfig(const std::string& path);
// Validates a config built in code; returns the list of problems (empty = valid).
std::string validateControllerConfig(const ControllerConfig& config);
// $JUMP_CONFIG_DIR/controller/controller.yaml
std::string defaultControllerConfigPath();

}  // namespace jump::fsm
