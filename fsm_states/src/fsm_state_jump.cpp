#include "jump_fsm/fsm_state_jump.h"

#include <algorithm>
#include <cmath>

#include "jump/interpolation.h"
#include "jump_fsm/flight_clock.h"
#include "jump_fsm/fsm_state_balance_stand.h"

namespace jump::fsm {
namespace {
constexpr double kPlannedRotationThreshold = 0.5;  // rad: above this the plan "rotates" (flip, spin)
}  // namespace

void landingPosture(const ControlFSMData& data, const LandingAim& aim, JointVector* q_out,
                    const JointVector* plan_posture) {
  const ControllerConfig& c = *data.config;
  const LegController& L = *data.legController;
  const LegKinematics& kin = L.kinematics();
  const StateEstimate& e = data.stateEstimator->estimate();
  // Attitude predicted attitude_lead_time ahead at the measured rate (flips still rotate fast when the
  // feet reach the ground: the posture is placed for the attitude the body will have at contact).
  Mat3 R = e.orientation.toRotationMatrix();  // body -> world
  const double turn = e.omegaWorld.norm() * aim.attitude_lead_time;
  if (turn > 1e-9) R = Eigen::AngleAxisd(turn, e.omegaWorld.normalized()).toRotationMatrix() * R;
  // Tilt: the rotation Q (in B) taking the body's z axis to the world vertical seen from B. Each leg's foot,
  // rotated by Q about its hip, reaches along gravity as it would from a level trunk. Bounded to the
  // configured angle.
  const Vec3 up_B = R.row(2).transpose();
  Quat Q = Quat::FromTwoVectors(Vec3::UnitZ(), up_B);
  const double angle = std::acos(std::max(-1.0, std::min(1.0, up_B.z())));
  if (angle > c.landing_max_attitude_compensation && angle > 1e-9)
    Q = Quat::Identity().slerp(c.landing_max_attitude_compensation / angle, Q);
  // Horizontal velocity in the heading frame H (level, yaw of the body): v_H = (R Q)^T v_W.
  const Mat3 RQ = R * Q.toRotationMatrix();
  const Vec3 v_H = RQ.transpose() * aim.velocity_W;
  // The posture's feet (B, level trunk) and their footprint around the CoM.
  std::array<Vec3, kNumLegs> q_posture, p_level;
  double x_max = -1e9, x_min = 1e9, y_max = -1e9, y_min = 1e9;
  for (int leg = 0; leg < kNumLegs; ++leg) {
    const Vec3 stand = L.standQ(leg);
    const double hip_offset = frontSign(leg) > 0 ? c.landing_front_hip_offset : c.landing_rear_hip_offset;
    q_posture[leg] = Vec3(stand.x(), stand.y() + hip_offset, c.landing_knee);
    if (c.landing_feet_at_stand_footprint) {
      // The stand's foot, landing_foot_extension lower (B, level trunk).
      Vec3 p = kin.footInBody(leg, stand);
      p.z() -= c.landing_foot_extension;
      Vec3 q = stand;
      if (kin.inverse(leg, p, &q) && q.allFinite()) q_posture[leg] = q;
    }
    if (plan_posture)
      q_posture[leg] = legJoints((*plan_posture), leg);
    p_level[leg] = kin.footInBody(leg, q_posture[leg]);
    x_max = std::max(x_max, p_level[leg].x());
    x_min = std::min(x_min, p_level[leg].x());
    y_max = std::max(y_max, p_level[leg].y());
    y_min = std::min(y_min, p_level[leg].y());
  }
  // Capture point (linear inverted pendulum): the robot stops over a support that reaches
  // v sqrt(h / g) in the direction of travel. Where the footprint falls short of it (sideways, mostly: the
  // stance is 0.24 m wide but 0.5 m long), shift all feet by the missing part; plus an optional linear term.
  const double h = std::max(0.1, data.model->standHeight());
  const double t_cp = c.landing_capture_gain * std::sqrt(h / data.model->gravity);
  auto missing = [](double cp, double reach_pos, double reach_neg) {
    if (cp > 0) return std::max(0.0, cp - reach_pos);
    return std::min(0.0, cp + reach_neg);
  };
  const double k = c.landing_capture_reach_factor;
  Vec3 shift(missing(t_cp * v_H.x(), k * x_max, -k * x_min) + c.landing_velocity_gain * v_H.x(),
             missing(t_cp * v_H.y(), k * y_max, -k * y_min) + c.landing_velocity_gain * v_H.y(), 0.0);
  const double n = shift.norm();
  if (n > c.landing_max_foot_shift) shift *= c.landing_max_foot_shift / n;
  for (int leg = 0; leg < kNumLegs; ++leg) {
    const Vec3 leg_shift =
        aim.shift_bounds ? Vec3(RQ.transpose() * boundedShift(*aim.shift_bounds, leg, RQ * shift)) : shift;
    const Vec3 p_shifted = p_level[leg] + leg_shift;
    // Rotate about the leg's own ab/ad joint: each leg keeps its length and points along gravity.
    const Vec3 hip = data.model->hipOffset(leg);
    Vec3 foot = hip + Q * (p_shifted - hip);
    // Trailing legs (their hips rise with the rotation) held higher: an under-rotated flip would put them down
    // first, and their push would add to the rotation.
    const Vec3 hip_rate_W = e.omegaWorld.cross(R * hip);
    // An under-rotated flip has them below B too (by the hip's drop at the predicted attitude): part of that
    // drop is added, at most the raise again (more tips a front flip over its front legs).
    if (aim.trailing_raise > 0 && hip_rate_W.z() > 0) {
      const double raise =
          aim.trailing_raise + std::min(aim.trailing_raise, aim.trailing_level_gain * std::max(0.0, -(R * hip).z()));
      foot += R.transpose() * Vec3(0, 0, raise);
    }
    Vec3 q = q_posture[leg];
    if (!kin.inverse(leg, foot, &q) || !q.allFinite()) q = q_posture[leg];
    setLegJoints(q_out, leg, q);
  }
}

FSM_State_Jump::FSM_State_Jump(ControlFSMData* data) : FSM_State(data, FsmStateName::kJump, "JUMP") {}

void FSM_State_Jump::refuse(const char* why) {
  refused_ = true;
  data_->report.refusal.assign(why);
  data_->report.refusal_new = true;
  data_->jump.pending = false;
  data_->jump.active = false;
  data_->desiredMode = ControlMode::kBalanceStand;
}

void FSM_State_Jump::chooseTaskProfile() {
  // What the task's class changes in the flight and the landing (task_profile.h, docs/controller.md).
  profile_ = config().profile(classifyTask(data_->jump.task));
}

void FSM_State_Jump::onEnter() {
  markEntered();
  refused_ = false;
  done_ = false;
  stage_ = JumpStage::kIdle;
  cue_since_ = -1;
  armed_ = false;
  FsmReport& r = data_->report;
  r.touchdown_detected = false;
  r.touchdown_time = 0;
  r.stage_time = 0;
  traj_ = data_->jump.selection.trajectory;
  if (!data_->jump.pending || !data_->jump.selection.ok || traj_ == nullptr) return refuse("no trajectory selected");
  if (traj_->frames.size() < 2) return refuse("selected trajectory has fewer than 2 frames");
  if (!isStanding(*data_)) return refuse("robot not standing");
  data_->jump.pending = false;
  data_->jump.active = true;

  const ControllerConfig& c = config();
  t_first_ = traj_->frames.front().t;
  takeoff_ = traj_->info.takeoff_time - t_first_;
  touchdown_ = traj_->info.touchdown_time - t_first_;
  if (!(touchdown_ > takeoff_) || !(takeoff_ > 0)) return refuse("trajectory has no take-off before touchdown");
  untuck_start_ = std::max(takeoff_, touchdown_ - c.untuck_lead_time);
  r.planned_touchdown_time = c.blend_duration + touchdown_;

  const TrajectoryFrame& last = traj_->frames.back();
  const TrajectoryFrame& first = traj_->frames.front();
  planned_rotation_ = (last.body_rpy - first.body_rpy).cwiseAbs().maxCoeff() > kPlannedRotationThreshold ||
                      isFlip(data_->jump.task.family) || data_->jump.task.family == JumpFamily::kYawSpin;
  // Planned final attitude (continuous rpy, e.g. pitch -2 pi, is the same rotation as 0).
  R_final_ = rotationFromRpy(last.body_rpy);
  traj_->sample(traj_->info.touchdown_time, &ref_);
  planned_touchdown_vel_W_ = ref_.body_vel_W;
  plan_landing_q_ = ref_.q;  // the plan's own touchdown posture
  chooseTaskProfile();
  odometry_.configure(c.leg_odometry_fit_window);
  odometry_.reset();
  odo_ = TakeoffOdometryEstimate{};
  planned_touchdown_z_ = ref_.body_pos_W.z();
  std::array<Vec3, kNumLegs> planned_feet_W;
  const Mat3 R_touchdown = rotationFromRpy(ref_.body_rpy);
  for (int leg = 0; leg < kNumLegs; ++leg)
    planned_feet_W[leg] = ref_.body_pos_W + R_touchdown * legs().kinematics().footInBody(leg, legJoints(ref_.q, leg));
  shift_bounds_ = landingShiftBounds(data_->jump.task, planned_feet_W,
                                     data_->model->foot_radius + c.landing_obstacle_clearance);
  if (profile_.untuck_from_plan) untuck_start_ = touchdown_;
  flight_clock_ = 0;
  ref_ = traj_->frames.front();

  for (int leg = 0; leg < kNumLegs; ++leg) {
    setLegJoints(&q_entry_, leg, legs().datas[leg].q);
    setLegJoints(&tuck_, leg, Vec3(sideSign(leg) * (frontSign(leg) > 0 ? c.tuck_front_q.x() : c.tuck_rear_q.x()),
                             frontSign(leg) > 0 ? c.tuck_front_q.y() : c.tuck_rear_q.y(),
                             frontSign(leg) > 0 ? c.tuck_front_q.z() : c.tuck_rear_q.z()));
  }
  gravityFeedForward(*data_, &tau_entry_);
  q_cmd_ = q_entry_;
  first_ = traj_->frames.front();
  // The feet as measured now (joints, IMU roll and pitch), in the plan's W: its first body pose and start yaw.
  const Vec3 rpy = rpyFromRotation(estimate().orientation.toRotationMatrix());
  plan_from_imu_yaw_ = first_.body_rpy.z() - rpy.z();
  const Mat3 R_tilt = rotationFromRpy(Vec3(rpy.x(), rpy.y(), first_.body_rpy.z()));
  for (int leg = 0; leg < kNumLegs; ++leg)
    start_feet_W_[leg] = first_.body_pos_W + R_tilt * legs().kinematics().footInBody(leg, legs().datas[leg].q);
  retarget_stance_ = c.stance_from_measured_feet;
  if (retarget_stance_) {
    retarget_.configure(c.stance_offset_release_time);
    retarget_.capture(legs().kinematics(), q_entry_, R_tilt, first_, data_->model->standJointVector());
    retarget_.apply(legs().kinematics(), first_.t, &first_);
  }
  filter_.configure(c.landing_filter_time_constant, data_->dt);
  stage_ = JumpStage::kBlend;
  r.stage = stage_;
}

void FSM_State_Jump::writeJointTargets(const JointVector& q, const JointVector& qd, const JointVector& tau_ff,
                                       const PdGains& gains) {
  LegController& L = legs();
  for (int leg = 0; leg < kNumLegs; ++leg) {
    LegControllerCommand& cmd = L.commands[leg];
    cmd.zero();
    for (int j = 0; j < kJointsPerLeg; ++j) {
      cmd.qDes[j] = q[jointIndex(leg, j)];
      cmd.qdDes[j] = qd[jointIndex(leg, j)];
      cmd.tauFeedForward[j] = tau_ff[jointIndex(leg, j)];
    }
    cmd.kpJoint = gains.kp.asDiagonal();
    cmd.kdJoint = gains.kd.asDiagonal();
  }
  q_cmd_ = q;
}

void FSM_State_Jump::runBlend(double tj) {
  const double T = config().blend_duration;
  const double s = smootherstep(tj / T);
  const double ds = smootherstepDerivative(tj / T) / T;
  const TrajectoryFrame& f0 = first_;
  JointVector q{}, qd{}, tau{};
  for (int i = 0; i < kNumJoints; ++i) {
    q[i] = lerp(q_entry_[i], f0.q[i], s);
    qd[i] = (f0.q[i] - q_entry_[i]) * ds;
    tau[i] = lerp(tau_entry_[i], f0.tau_ff[i], s);
  }
  writeJointTargets(q, qd, tau, config().jump_stance_gains);
}

void FSM_State_Jump::runStance(double tau) {
  // Frames interpolated linearly at the control rate (ref_ sampled in run()); Eq. 15 feed-forward + PD, plus
  // the trunk feedback when configured. The planted legs' odometry of this tick serves both the feedback and
  // the take-off fit (kept as residuals against the plan, takeoff_odometry.h: one raw sample is too noisy; also
  // with a position source, which may drop out).
  JointVector tau_ff = ref_.tau_ff;
  Vec3 p, v;
  if (legOdometry(&p, &v)) {
    odometry_.addSample(tau, p, v, ref_.body_pos_W, ref_.body_vel_W);
    if (config().stance_feedback.enabled()) addStanceFeedback(p, v, &tau_ff);
  }
  writeJointTargets(ref_.q, ref_.qd, tau_ff, config().jump_stance_gains);
}

void FSM_State_Jump::runFlight(double tau) {
  const ControllerConfig& c = config();
  if (profile_.use_plan_flight) {
    writeJointTargets(ref_.q, ref_.qd, ref_.tau_ff, c.flight_gains);
    return;
  }
  // Ramp from the take-off command into the tuck (quintic, tuck_ramp_duration).
  const double x = (tau - takeoff_) / c.tuck_ramp_duration;
  const double s = smootherstep(x), ds = smootherstepDerivative(x) / c.tuck_ramp_duration;
  JointVector q{}, qd{};
  for (int i = 0; i < kNumJoints; ++i) {
    q[i] = lerp(q_phase_start_[i], tuck_[i], s);
    qd[i] = (tuck_[i] - q_phase_start_[i]) * ds;
  }
  writeJointTargets(q, qd, zeros_, c.flight_gains);
}

void FSM_State_Jump::runUntuck(double tau) {
  const ControllerConfig& c = config();
  if (profile_.untuck_from_plan) {
    // The plan's swing has ended in its touchdown posture: hold it until contact (and land from it).
    q_landing_ = plan_landing_q_;
    writeJointTargets(plan_landing_q_, zeros_, zeros_, c.flight_gains);
    return;
  }
  landingPosture(*data_, landingAim(), &q_landing_, profile_.landing_posture_from_plan ? &plan_landing_q_ : nullptr);
  const double s = smootherstep((tau - untuck_start_) / c.untuck_duration);
  JointVector q{};
  for (int i = 0; i < kNumJoints; ++i) q[i] = lerp(q_phase_start_[i], q_landing_[i], s);
  writeJointTargets(q, zeros_, zeros_, c.flight_gains);
}

LandingAim FSM_State_Jump::landingAim() const {
  LandingAim aim;
  // Velocity: measured, else the plan's.
  aim.velocity_W = data_->stateEstimator->hasBodyPosition() ? estimate().vWorld : planned_touchdown_vel_W_;
  aim.attitude_lead_time = profile_.attitude_lead_time;
  aim.trailing_raise = profile_.trailing_feet_raise;
  aim.trailing_level_gain = profile_.trailing_feet_level_gain;
  aim.shift_bounds = &shift_bounds_;
  return aim;
}

void FSM_State_Jump::startLanding(double tj, bool detected) {
  stage_ = JumpStage::kLanding;
  touchdown_at_ = tj;
  FsmReport& r = data_->report;
  r.touchdown_detected = detected;
  r.touchdown_time = tj;
  // Eq. 16 starts from the measured joints: the command begins where the legs are.
  JointVector q_meas{};
  for (int leg = 0; leg < kNumLegs; ++leg) setLegJoints(&q_meas, leg, legs().datas[leg].q);
  filter_.reset(q_meas);
  // The landing target starts at the current landing posture (or, if the untuck never ran, the command).
  if (r.stage != JumpStage::kUntuck)
    landingPosture(*data_, landingAim(), &q_landing_, profile_.landing_posture_from_plan ? &plan_landing_q_ : nullptr);
  if (config().landing_body_tracking) startBodyLanding(q_meas);
}

void FSM_State_Jump::startBodyLanding(const JointVector& q_meas) {
  // Touchdown state: feet relative to B in world axes (d_i = R p_i), all put on the plane of the lowest foot
  // (flat ground or desk: the legs not yet down reach for it), B's velocity and the attitude relative to the
  // heading frame H (level, the body's yaw).
  const LegKinematics& kin = legs().kinematics();
  const StateEstimate& e = estimate();
  const Mat3 R = e.orientation.toRotationMatrix();
  double z_min = 1e9;
  for (int leg = 0; leg < kNumLegs; ++leg) {
    const Vec3 q = legJoints(q_meas, leg);
    land_feet_W_[leg] = R * kin.footInBody(leg, q);
    z_min = std::min(z_min, land_feet_W_[leg].z());
  }
  for (auto& d : land_feet_W_) d.z() = z_min;
  const double yaw = rpyFromRotation(R).z();
  R_heading_ = Eigen::AngleAxisd(yaw, Vec3::UnitZ()).toRotationMatrix();
  // Final body offset from B at touchdown: level, over the landed footprint as the stand footprint sits under B.
  Vec3 stand_centroid = Vec3::Zero(), landed_centroid = Vec3::Zero();
  for (int leg = 0; leg < kNumLegs; ++leg) {
    stand_centroid += kin.footInBody(leg, legs().standQ(leg)) / kNumLegs;
    landed_centroid += land_feet_W_[leg] / kNumLegs;
  }
  land_offset_final_ = landed_centroid - R_heading_ * stand_centroid;
  land_offset_final_.z() = z_min - stand_centroid.z();
  land_vel_W_ = data_->stateEstimator->hasBodyPosition() ? e.vWorld : planned_touchdown_vel_W_;
  // Attitude relative to H as a rotation vector (in H), and the rotation rate in H.
  const Eigen::AngleAxisd aa(R_heading_.transpose() * R);
  land_rot0_H_ = aa.angle() * aa.axis();
  land_rot0_H_.z() = 0;  // yaw stays where it landed
  land_omega_H_ = R_heading_.transpose() * e.omegaWorld;
  land_omega_H_.z() = 0;
  land_q_prev_ = q_meas;
}

namespace {
// Critically damped return to 0 from x0 with initial rate v0: x(t) = (x0 + (v0 + w x0) t) e^(-w t).
double settle(double x0, double v0, double w, double t) { return (x0 + (v0 + w * x0) * t) * std::exp(-w * t); }
}  // namespace

void FSM_State_Jump::bodyLandingTargets(double since, JointVector* q_target) {
  const ControllerConfig& c = config();
  const LegKinematics& kin = legs().kinematics();
  // Body offset from B at touchdown (W), and attitude R_des = R_H exp(r).
  Vec3 offset, r;
  for (int i = 0; i < 3; ++i) {
    const double w = i < 2 ? c.landing_body_settle_rate : c.landing_body_settle_rate_z;
    offset[i] = land_offset_final_[i] + settle(-land_offset_final_[i], land_vel_W_[i], w, since);
    r[i] = settle(land_rot0_H_[i], land_omega_H_[i], c.landing_rotation_settle_rate, since);
  }
  const double angle = r.norm();
  const Mat3 R_des = R_heading_ * (angle > 1e-12 ? Eigen::AngleAxisd(angle, r / angle).toRotationMatrix()
                                                 : Mat3::Identity());
  for (int leg = 0; leg < kNumLegs; ++leg) {
    const Vec3 p_B = R_des.transpose() * (land_feet_W_[leg] - offset);
    Vec3 q = legJoints(land_q_prev_, leg);
    if (kin.inverse(leg, p_B, &q) && q.allFinite()) setLegJoints(&land_q_prev_, leg, q);
  }
  *q_target = land_q_prev_;
}

Mat3 FSM_State_Jump::planFromImu() const {
  return Eigen::AngleAxisd(plan_from_imu_yaw_, Vec3::UnitZ()).toRotationMatrix();
}

bool FSM_State_Jump::legOdometry(Vec3* position_W, Vec3* velocity_W) const {
  // B's position and velocity (W of the plan) from the legs the plan has on the ground: a planted foot at p (B,
  // from B) moving at v_rel relative to the body gives v_B = -R (v_rel + omega x p); B = foot - R p horizontally
  // from the feet latched at the jump's start, z_B = -(R p).z + foot radius over the ground they stand on.
  const StateEstimate& e = estimate();
  const Mat3 R = planFromImu() * e.orientation.toRotationMatrix();
  Vec3 p = Vec3::Zero(), v = Vec3::Zero();
  int n = 0;
  for (int leg = 0; leg < kNumLegs; ++leg) {
    if (!ref_.contact[leg]) continue;
    const LegControllerData& d = legs().datas[leg];
    const Vec3 p_B = data_->model->hipOffset(leg) + d.p;
    const Vec3 foot_from_B_W = R * p_B;
    p += Vec3(start_feet_W_[leg].x() - foot_from_B_W.x(), start_feet_W_[leg].y() - foot_from_B_W.y(),
              -foot_from_B_W.z() + data_->model->foot_radius);
    v += -(R * (d.v + e.omegaBody.cross(p_B)));
    ++n;
  }
  if (n == 0) return false;
  *position_W = p / n;
  *velocity_W = v / n;
  return true;
}

void FSM_State_Jump::addStanceFeedback(const Vec3& p, const Vec3& v, JointVector* tau_ff) const {
  // The trunk's error against the plan from the IMU and the planted legs' odometry (p, v: B in the plan's W),
  // as a wrench shared by the planted feet and added to their feed-forward (stance_feedback.h).
  const StateEstimate& e = estimate();
  const Mat3 R = planFromImu() * e.orientation.toRotationMatrix();  // B -> W of the plan
  const Mat3 dR = rotationFromRpy(ref_.body_rpy) * R.transpose();    // measured -> planned, W
  TrunkError err;
  err.position_W = ref_.body_pos_W - p;
  err.velocity_W = ref_.body_vel_W - v;
  err.rotation_W = 0.5 * Vec3(dR(2, 1) - dR(1, 2), dR(0, 2) - dR(2, 0), dR(1, 0) - dR(0, 1));
  err.omega_W = ref_.body_omega_W - R * e.omegaBody;
  const StanceFeedbackGains& g = config().stance_feedback;
  const Mat3 I_W = R * data_->model->body_inertia_B.asDiagonal() * R.transpose();
  Vec3 F, M;
  stanceWrench(g, err, data_->model->mass, I_W, &F, &M);
  std::array<bool, kNumLegs> planted{};
  std::array<Vec3, kNumLegs> foot_from_B_W, f_W;
  for (int leg = 0; leg < kNumLegs; ++leg) {
    planted[leg] = ref_.contact[leg] != 0;
    foot_from_B_W[leg] = R * (data_->model->hipOffset(leg) + legs().datas[leg].p);
  }
  distributeWrench(planted, foot_from_B_W, F, M, g.max_foot_force, &f_W);
  for (int leg = 0; leg < kNumLegs; ++leg) {
    if (!planted[leg]) continue;
    const Vec3 tau_leg = legs().torqueForFootForce(leg, -(R.transpose() * f_W[leg]));
    for (int j = 0; j < kJointsPerLeg; ++j) (*tau_ff)[jointIndex(leg, j)] += tau_leg[j];
  }
}

void FSM_State_Jump::advanceFlightClock(double tau) {
  // Planned clock unless the flight clock follows the measured fall (flightClockRate, flight_clock.h). The
  // height source is chosen every tick: the estimator's body position while it has one, else (or when the
  // config says so) the planted legs' odometry at take-off, propagated ballistically.
  if (!profile_.flight_clock_from_measured_fall) {
    flight_clock_ = tau;
    return;
  }
  const bool odometry = config().flight_clock_from_leg_odometry_only || !data_->stateEstimator->hasBodyPosition();
  if (odometry && !odo_.valid) {
    flight_clock_ = tau;
    return;
  }
  const double g = data_->model->gravity;
  const StateEstimate& e = estimate();
  double z = e.position.z(), vz = e.vWorld.z();
  if (odometry) {
    const double t = tau - odo_.t;
    z = odo_.position_W.z() + odo_.velocity_W.z() * t - 0.5 * g * t * t;
    vz = odo_.velocity_W.z() - g * t;
  }
  flight_clock_ += flightClockRate(z, vz, planned_touchdown_z_, touchdown_ - flight_clock_, g, data_->dt) * data_->dt;
}

void FSM_State_Jump::detectTouchdown(double tau, double tj) {
  const ControllerConfig& c = config();
  if (tau < takeoff_ + c.touchdown_min_flight_time) return;
  // Armed once the legs hold the landing posture: swinging legs need torque, which the torque-based force
  // estimate would read as contact, and their reaction shakes the trunk (MuJoCo: up to 22 m/s^2 on the IMU
  // during a fast untuck). Once armed, a held posture in free fall needs almost no torque and the IMU reads
  // almost no specific force (< 1 m/s^2), while a foot touching down makes it jump (15-60 m/s^2): with an
  // accelerometer (touchdown_min_specific_force > 0) the cue must coincide with such an impact.
  // An earlier contact waits for the arming (at most untuck_duration): every pre-arming cue tried (three
  // times the force with twice the impact reading) also fired on fast untucks in MuJoCo.
  // Armed (latched) when the untuck ramp is over and the legs have caught up with it (every joint slower than
  // touchdown_arm_joint_speed), or at the latest touchdown_arm_timeout after the ramp.
  if (!armed_) {
    const double since = tau - (untuck_start_ + (profile_.untuck_from_plan ? 0.0 : c.untuck_duration));
    double fastest = 0;
    for (int leg = 0; leg < kNumLegs; ++leg) fastest = std::max(fastest, legs().datas[leg].qd.cwiseAbs().maxCoeff());
    armed_ = since >= 0 && (fastest < c.touchdown_arm_joint_speed || since >= c.touchdown_arm_timeout);
  }
  if (!armed_) {
    cue_since_ = -1;
    return;
  }
  const bool impact = c.touchdown_min_specific_force <= 0 || estimate().aBody.norm() > c.touchdown_min_specific_force;
  const auto& f = data_->stateEstimator->footForceW();
  bool cue = false;
  for (int leg = 0; leg < kNumLegs && impact; ++leg) {
    if (f[leg].z() > c.touchdown_force_threshold) cue = true;
    // The knee pushed past its command by a foot on the ground is being bent (qd > 0); a knee still catching up
    // with a fast untuck lags by as much but is extending (left_flip_ground_000 without motion capture: 0.26 rad
    // at -11 rad/s while the flip's rotation kept the IMU at 5 m/s^2, 70 ms before touchdown).
    const LegControllerData& d = legs().datas[leg];
    if (d.q[kKnee] - q_cmd_[jointIndex(leg, kKnee)] > c.touchdown_knee_deflection && d.qd[kKnee] > 0) cue = true;
  }
  if (!cue) {
    cue_since_ = -1;
    return;
  }
  if (cue_since_ < 0) cue_since_ = tj;
  if (tj - cue_since_ + 0.5 * data_->dt >= c.touchdown_confirm_time) startLanding(tj, true);
}

void FSM_State_Jump::runLanding(double tj) {
  const ControllerConfig& c = config();
  const double since = tj - touchdown_at_;
  // Filter input: the landing posture decaying into the stand.
  const double s = smoothstep(since / c.landing_stand_blend_duration);
  JointVector target{};
  if (c.landing_body_tracking) {
    bodyLandingTargets(since, &target);
  } else {
    for (int leg = 0; leg < kNumLegs; ++leg) {
      const Vec3 qs = legs().standQ(leg);
      for (int j = 0; j < kJointsPerLeg; ++j) target[jointIndex(leg, j)] = lerp(q_landing_[jointIndex(leg, j)], qs[j], s);
    }
  }
  const JointVector& q = filter_.step(target);
  PdGains g = c.landing_gains;
  g.kp *= c.landing_gains_scale;
  g.kd *= c.landing_gains_scale;
  // Stiffness ramp: the legs catch the impact as dampers first and stiffen over landing_stiffness_ramp_time,
  // so the impact's energy is dissipated instead of stored in the PD spring and returned as a bounce.
  if (c.landing_stiffness_ramp_time > 0)
    g.kp *= lerp(c.landing_initial_stiffness, 1.0, smoothstep(since / c.landing_stiffness_ramp_time));
  JointVector tau{};
  gravityFeedForward(*data_, &tau);
  for (auto& t : tau) t *= s;
  writeJointTargets(q, zeros_, tau, g);
  if (since >= c.landing_stand_blend_duration) stage_ = JumpStage::kSettle;
  if (since >= c.settle_duration && isStanding(*data_)) {
    done_ = true;
  } else if (since >= c.settle_timeout) {
    data_->report.fault.assign("did not settle into a stand after landing");
    data_->desiredMode = ControlMode::kDamping;
  }
}

void FSM_State_Jump::run() {
  if (refused_ || traj_ == nullptr) {
    // Refused at entry: hold the stand until the FSM hands back to BalanceStand.
    commandStandPosture(data_, data_->model->standJointVector(), config().stand_gains, 1.0);
    return;
  }
  const ControllerConfig& c = config();
  const double tj = timeInState();
  const double tau = tj - c.blend_duration;
  if (stage_ == JumpStage::kBlend && tau >= 0) stage_ = JumpStage::kStance;
  if (stage_ == JumpStage::kStance && tau >= takeoff_) {
    stage_ = JumpStage::kFlight;
    q_phase_start_ = q_cmd_;
    flight_clock_ = takeoff_;
    odo_ = odometry_.estimate();
  }
  // Flight reference clock (trajectory time): the planned clock, or one that follows the measured fall.
  const bool flying = stage_ == JumpStage::kFlight || stage_ == JumpStage::kUntuck;
  if (flying) advanceFlightClock(tau);
  const double tf = flying ? flight_clock_ : tau;
  if (stage_ == JumpStage::kFlight && tf >= untuck_start_) {
    stage_ = JumpStage::kUntuck;
    q_phase_start_ = q_cmd_;
  }
  // Reference at the control rate: frames linearly interpolated (held at the planned touchdown).
  if (tau >= 0) {
    const double t_ref = t_first_ + std::min(tf, touchdown_);
    traj_->sample(t_ref, &ref_);
    if (retarget_stance_ && (stage_ == JumpStage::kStance || stage_ == JumpStage::kFlight))
      retarget_.apply(legs().kinematics(), t_ref, &ref_);
  }
  if (flying) {
    data_->report.stage = stage_;
    detectTouchdown(tf, tj);
    if (stage_ != JumpStage::kLanding && tf >= touchdown_ + c.touchdown_late_timeout) startLanding(tj, false);
  }
  switch (stage_) {
    case JumpStage::kBlend: runBlend(tj); break;
    case JumpStage::kStance:
      runStance(tau);
      break;
    case JumpStage::kFlight: runFlight(tf); break;
    case JumpStage::kUntuck: runUntuck(tf); break;
    case JumpStage::kLanding:
    case JumpStage::kSettle: runLanding(tj); break;
    case JumpStage::kIdle: break;
  }
  data_->report.stage = stage_;
  data_->report.stage_time = tj;
}

FsmStateName FSM_State_Jump::checkTransition() {
  if (data_->desiredMode == ControlMode::kPassive || data_->desiredMode == ControlMode::kDamping)
    return stateOfMode(data_->desiredMode);
  if (refused_) return FsmStateName::kBalanceStand;
  if (done_) {
    data_->desiredMode = ControlMode::kBalanceStand;
    return FsmStateName::kBalanceStand;
  }
  return stateName;
}

void FSM_State_Jump::onExit() {
  if (done_) ++data_->report.jumps_completed;
  data_->jump.active = false;
  data_->jump.pending = false;
  stage_ = JumpStage::kIdle;
  data_->report.stage = JumpStage::kIdle;
}

bool FSM_State_Jump::checkSafeOrientation(const char** why) const {
  if (refused_ || traj_ == nullptr) return FSM_State::checkSafeOrientation(why);
  const ControllerConfig& c = config();
  const Mat3 R = estimate().orientation.toRotationMatrix();
  switch (stage_) {
    case JumpStage::kBlend:
    case JumpStage::kStance:
      if (tiltBetween(R, rotationFromRpy(ref_.body_rpy)) > c.max_attitude_error_stance) {
        *why = "attitude left the plan during the push";
        return false;
      }
      return true;
    case JumpStage::kFlight:
    case JumpStage::kUntuck:
      if (planned_rotation_) return true;  // planned rotation: the flight attitude is the plan's business
      if (tiltBetween(R, rotationFromRpy(ref_.body_rpy)) > c.max_tilt_outside_rotation) {
        *why = "attitude outside the safe range in flight (no rotation planned)";
        return false;
      }
      return true;
    case JumpStage::kLanding:
    case JumpStage::kSettle:
      if (tiltBetween(R, R_final_) > c.max_rotation_error_landing) {
        *why = "landed too far from the planned attitude";
        return false;
      }
      return true;
    case JumpStage::kIdle: break;
  }
  return FSM_State::checkSafeOrientation(why);
}

}  // namespace jump::fsm
