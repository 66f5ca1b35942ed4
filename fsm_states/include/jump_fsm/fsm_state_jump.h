#pragma once
// FSM_State_Jump: plays the selected library trajectory and lands (paper IV-C, docs/controller.md).
//
// Stages (durations in seconds, clock = time since the state was entered):
//   Blend   stand -> first frame (quintic, blend_duration), stance gains
//   Stance  planned push: frames (200 Hz) linearly interpolated at the control rate; Eq. 15
//           tau = tau_ff + Kp (q_ref - q) + Kd (qd_ref - qd) (the back end applies the PD part)
//   Flight  after the planned take-off: the plan's swing, or a ramp into the configured tuck (flips)
//   Untuck  untuck_lead_time before the planned touchdown: into the landing posture, placed every tick from
//           the measured attitude and velocity (feet ahead of the hips along the travel, knees straighter)
//   (by the task's class, task_profile.h: e.g. a front or rear jump over a ground obstacle runs the flight
//    clock on the measured fall, the plan's swing to the planned touchdown, then holds its touchdown joints)
//   Landing first detected foot contact (measured leg state; the planned time only as a late fallback):
//           landing gains, Eq. 16 low-pass from the measured joints toward the landing posture decaying to
//           the stand
//   Settle  hold the stand until the standing check passes, then hand over to BalanceStand.
// Refuses to start (status + back to BalanceStand) when no trajectory was selected or the robot is not
// standing. run() allocates nothing and does no I/O.
#include "jump/trajectory.h"
#include "jump_fsm/fsm_state.h"
#include "jump_fsm/landing_clearance.h"
#include "jump_fsm/landing_filter.h"
#include "jump_fsm/stance_feedback.h"
#include "jump_fsm/stance_retarget.h"
#include "jump_fsm/takeoff_odometry.h"

namespace jump::fsm {

// What the landing posture aims for, besides the measured attitude (all vectors in the estimator's W).
struct LandingAim {
  Vec3 velocity_W = Vec3::Zero();      // m/s, B's horizontal velocity at touchdown (measured, else planned)
  double attitude_lead_time = 0.0;     // s, placed for the attitude this far ahead at the measured rate
  double trailing_raise = 0.0;         // m, feet of the legs whose hips rise with the rotation held higher
  double trailing_level_gain = 0.0;    // and by this fraction of their hip's drop below B
  const LandingShiftBounds* shift_bounds = nullptr;  // per foot, keeps the shifted feet off ground obstacles
};

class FSM_State_Jump : public FSM_State {
 public:
  explicit FSM_State_Jump(ControlFSMData* data);
  void onEnter() override;
  void run() override;
  FsmStateName checkTransition() override;
  void onExit() override;
  bool checkSafeOrientation(const char** why) const override;

  JumpStage stage() const { return stage_; }

 private:
  void runBlend(double tj);
  void runStance(double tau);
  void runFlight(double tau);
  void runUntuck(double tau);
  void runLanding(double tj);
  void detectTouchdown(double tau, double tj);
  void advanceFlightClock(double tau);
  Mat3 planFromImu() const;  // rotation taking the estimator's W to the plan's (yaws at the jump's start)
  bool legOdometry(Vec3* position_W, Vec3* velocity_W) const;
  void addStanceFeedback(const Vec3& p, const Vec3& v, JointVector* tau_ff) const;
  LandingAim landingAim() const;
  // The profile of the task's class (classifyTask, ControllerConfig::task_profiles).
  void chooseTaskProfile();
  void startLanding(double tj, bool detected);
  void startBodyLanding(const JointVector& q_meas);
  void bodyLandingTargets(double since, JointVector* q_target);
  void writeJointTargets(const JointVector& q, const JointVector& qd, const JointVector& tau_ff, const PdGains& gains);
  void refuse(const char* why);

  const Trajectory* traj_ = nullptr;
  JumpStage stage_ = JumpStage::kIdle;
  bool refused_ = false;
  bool done_ = false;
  bool planned_rotation_ = false;  // the plan turns more than ~30 deg: no attitude check in flight
  TaskProfile profile_;            // the task class's flight and landing choices (chooseTaskProfile)
  JointVector plan_landing_q_{};
  double t_first_ = 0;             // s, time of the first frame
  double takeoff_ = 0;             // s, planned take-off, trajectory clock
  double touchdown_ = 0;           // s, planned touchdown, trajectory clock
  double untuck_start_ = 0;        // s, trajectory clock
  double flight_clock_ = 0;        // s, trajectory clock of the flight reference (= tau unless measured)
  double planned_touchdown_z_ = 0; // m, B's planned height at touchdown (W)
  TakeoffOdometry odometry_;       // stance samples of B's position and velocity from the planted legs
  TakeoffOdometryEstimate odo_;    // its fit at take-off (W of the plan), latched when the flight starts
  LandingShiftBounds shift_bounds_;             // the landing shift's per-foot range (ground obstacles)
  std::array<Vec3, kNumLegs> start_feet_W_{};  // m, feet measured at the jump's start (W of the plan)
  double plan_from_imu_yaw_ = 0;   // rad, the plan's start yaw minus the IMU's at the jump's start
  double touchdown_at_ = 0;        // s, jump clock of the (detected or assumed) touchdown
  double cue_since_ = -1;          // s, jump clock since a touchdown cue holds
  bool armed_ = false;             // touchdown cues count (legs hold the landing posture)
  Mat3 R_final_ = Mat3::Identity();  // planned final attitude (body -> world)
  Vec3 planned_touchdown_vel_W_ = Vec3::Zero();
  TrajectoryFrame ref_;            // sampled reference (member: no allocation in run)
  TrajectoryFrame first_;          // first frame, retargeted to the measured feet: the blend's target
  bool retarget_stance_ = false;   // stance references from the measured feet (StanceRetarget)
  StanceRetarget retarget_;
  JointVector q_entry_{}, tau_entry_{};
  JointVector q_phase_start_{};    // command at the start of the flight / untuck ramp
  JointVector q_landing_{};        // landing posture (latched at touchdown)
  JointVector q_cmd_{};            // last joint command
  JointVector zeros_{};
  JointVector tuck_{};
  LandingFilter filter_;
  // Body impedance landing (landing_body_tracking), latched at touchdown.
  std::array<Vec3, kNumLegs> land_feet_W_{};  // feet relative to B at touchdown, world axes, on one plane
  Mat3 R_heading_ = Mat3::Identity();         // level frame with the body's yaw at touchdown
  Vec3 land_offset_final_ = Vec3::Zero();     // m, final B relative to B at touchdown (W)
  Vec3 land_vel_W_ = Vec3::Zero();            // m/s, B's velocity at touchdown (W)
  Vec3 land_rot0_H_ = Vec3::Zero();           // rad, roll/pitch rotation vector at touchdown (H)
  Vec3 land_omega_H_ = Vec3::Zero();          // rad/s, roll/pitch rate at touchdown (H)
  JointVector land_q_prev_{};                 // last IK solution (seed and fallback)
};

// The landing posture: configured hips/knees (or the plan's touchdown joints, `plan_posture` when not null),
// feet shifted along the horizontal velocity, rotated through the measured tilt
// (bounded) so the legs reach along gravity; IK per leg (fallback: the joint posture). Exposed for tests.
void landingPosture(const ControlFSMData& data, const LandingAim& aim, JointVector* q_out,
                    const JointVector* plan_posture = nullptr);

}  // namespace jump::fsm
