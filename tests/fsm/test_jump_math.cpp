// Hand-computed checks of the control law: frame interpolation at the control rate, Eq. 15, Eq. 16, and the
// signs of the landing posture.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "fsm_test_support.h"
#include "jump_fsm/flight_clock.h"
#include "jump_fsm/fsm_state_jump.h"
#include "jump_fsm/landing_filter.h"
#include "jump_fsm/fsm_state_balance_stand.h"

namespace jump::fsm {
namespace {
using namespace jump::fsm::testing;

// --- Flight clock of obstacle jumps -------------------------------------------------------------------------
TEST(FlightClock, RunsAtThePlannedRateWhenTheBodyFallsAsPlanned) {
  // At 0.40 m rising at 1 m/s, touchdown planned at 0.30 m: T = (1 + sqrt(1 + 2 g 0.1)) / g, hand-computed.
  const double g = 9.81, T = (1.0 + std::sqrt(1.0 + 2 * g * 0.1)) / g;
  EXPECT_NEAR(flightClockRate(0.40, 1.0, 0.30, T, g, 0.002), 1.0, 1e-12);
  // A longer fall than planned slows the clock (the reference waits for the body), a shorter one speeds it up.
  EXPECT_NEAR(flightClockRate(0.40, 1.0, 0.30, 0.8 * T, g, 0.002), 0.8, 1e-12);
  EXPECT_NEAR(flightClockRate(0.40, 1.0, 0.30, 1.5 * T, g, 0.002), 1.5, 1e-12);
  // Bounded both ways.
  EXPECT_EQ(flightClockRate(0.40, 1.0, 0.30, 0.1 * T, g, 0.002), kFlightClockMinRate);
  EXPECT_EQ(flightClockRate(0.40, 1.0, 0.30, 5.0 * T, g, 0.002), kFlightClockMaxRate);
}

TEST(FlightClock, BelowTheTouchdownHeightTheClockRunsFastestBecauseContactIsNow) {
  const double g = 9.81;
  // Falling below the planned touchdown height (an early contact): never reaches it again.
  EXPECT_EQ(flightClockRate(0.25, -1.0, 0.30, 0.05, g, 0.002), kFlightClockMaxRate);
  // Below it and rising too slowly to climb back.
  EXPECT_EQ(flightClockRate(0.25, 0.5, 0.30, 0.05, g, 0.002), kFlightClockMaxRate);
  // Reaching it within one control period.
  EXPECT_EQ(flightClockRate(0.3001, -2.0, 0.30, 0.05, g, 0.002), kFlightClockMaxRate);
}

TEST(FlightClock, ABadEstimateOrAPassedTouchdownKeepsThePlannedClock) {
  const double g = 9.81, nan = std::nan("");
  EXPECT_EQ(flightClockRate(nan, -1.0, 0.30, 0.1, g, 0.002), 1.0);
  EXPECT_EQ(flightClockRate(0.4, nan, 0.30, 0.1, g, 0.002), 1.0);
  EXPECT_EQ(flightClockRate(0.4, -1.0, nan, 0.1, g, 0.002), 1.0);
  EXPECT_EQ(flightClockRate(0.4, INFINITY, 0.30, 0.1, g, 0.002), 1.0);
  EXPECT_EQ(flightClockRate(0.4, -1.0, 0.30, 0.0, g, 0.002), 1.0);
  EXPECT_EQ(flightClockRate(0.4, -1.0, 0.30, -0.01, g, 0.002), 1.0);
}

// --- Eq. 15 -------------------------------------------------------------------------------------------
TEST(Eq15, MotorLawHandComputed) {
  JointCommands c;
  c.tau_ff[4] = 2.0;
  c.kp[4] = 50.0;
  c.kd[4] = 2.0;
  c.q_des[4] = 1.0;
  c.qd_des[4] = 0.5;
  // 2 + 50 (1.0 - 0.9) + 2 (0.5 - 1.5) = 2 + 5 - 2 = 5 Nm.
  EXPECT_NEAR(motorTorque(c, 4, 0.9, 1.5, 24.0), 5.0, 1e-12);
  EXPECT_NEAR(jointPdTorque(2.0, 50.0, 2.0, 1.0, 0.9, 0.5, 1.5), 5.0, 1e-12);
  // Clamped at the motor limit, both signs: 2 + 50 * 1 = 52 -> 24; 2 - 50 * 1 = -48 -> -24.
  EXPECT_NEAR(motorTorque(c, 4, 0.0, 0.5, 24.0), 24.0, 1e-12);
  EXPECT_NEAR(motorTorque(c, 4, 2.0, 0.5, 24.0), -24.0, 1e-12);
}

// --- Eq. 16 -------------------------------------------------------------------------------------------
TEST(Eq16, AlphaAndStepsHandComputed) {
  LandingFilter f(0.01, 0.001);            // t = 10 ms, Ts = 1 ms
  EXPECT_NEAR(f.alpha(), std::exp(-0.1), 1e-15);
  EXPECT_NEAR(f.alpha(), 0.904837418035960, 1e-12);
  JointVector zero{}, one{};
  one.fill(1.0);
  f.reset(zero);
  EXPECT_NEAR(f.step(one)[0], 0.095162581964040, 1e-12);  // 1 - alpha
  EXPECT_NEAR(f.step(one)[5], 0.181269246922018, 1e-12);  // 1 - alpha^2
  EXPECT_NEAR(f.step(one)[11], 0.259181779318282, 1e-12); // 1 - alpha^3
}

TEST(Eq16, SameResponseInSecondsAt1kHzAnd500Hz) {
  LandingFilter fast(0.03, 0.001), slow(0.03, 0.002);
  JointVector start{}, target{};
  start.fill(1.6);
  target.fill(1.2);
  fast.reset(start);
  slow.reset(start);
  for (int i = 0; i < 30; ++i) fast.step(target);  // 30 ms
  for (int i = 0; i < 15; ++i) slow.step(target);  // 30 ms
  const double expected = 1.2 + 0.4 * std::exp(-1.0);  // one time constant
  EXPECT_NEAR(fast.value()[2], expected, 1e-12);
  EXPECT_NEAR(slow.value()[2], expected, 1e-12);
}

// --- Interpolation of 200 Hz frames at 1 kHz, through the jump state --------------------------------------
// A 3-frame-per-quantity ramp: frame k (t = 5k ms) has FR hip q = -0.8 + 0.1 k, tau_ff = 2 k, qd = 0.3 k.
TrajectoryLibrary rampLibrary() {
  const RobotModel& m = robot();
  Trajectory t;
  t.info.frame_rate_hz = 200.0;
  t.info.takeoff_time = 0.05;
  t.info.touchdown_time = 0.30;
  for (int k = 0; k <= 80; ++k) {
    TrajectoryFrame f;
    for (auto& v : f.foot_force_W) v.setZero();
    f.t = 0.005 * k;
    f.phase = f.t < 0.05 ? JumpPhase::kFourFeet : JumpPhase::kFlight;
    f.q = m.standJointVector();
    f.q[kFR * 3 + kHip] = -0.8 + 0.1 * std::min(k, 10);
    f.tau_ff[kFR * 3 + kHip] = 2.0 * std::min(k, 10);  // within the plausibility check's 1.5 x torque limit
    f.qd[kFR * 3 + kHip] = 0.3 * k;
    t.frames.push_back(f);
  }
  LibraryEntry e;
  e.id = "ramp";
  e.task = frontJump(0.2);
  e.feasible = true;
  return TrajectoryLibrary::fromEntries({e}, {t});
}

// Sensors of a robot standing still at the stand at time `t`.
RobotSensors standingSensors(double t) {
  RobotSensors s;
  s.time = t;
  s.q = robot().standJointVector();
  return s;
}

TEST(Interpolation, FramesLinearlyInterpolatedAtTheControlRateAndEq15) {
  const TrajectoryLibrary lib = rampLibrary();
  ControllerConfig cfg = defaultConfig();
  JumpController ctrl(robot(), cfg, &lib);
  std::string why;
  JointCommands cmd;
  long tick = 0;
  auto tickAt = [&](const RobotSensors& s) { ctrl.runOnce(s, &cmd); ++tick; };
  ASSERT_TRUE(ctrl.requestControlMode(ControlMode::kStandUp, &why));
  while (tick * 0.001 < cfg.stand_up_duration + 0.5) tickAt(standingSensors(tick * 0.001));
  ASSERT_EQ(ctrl.status().state, FsmStateName::kBalanceStand);
  ASSERT_TRUE(ctrl.requestJump(frontJump(0.2), 1, &why)) << why;
  // The jump state is entered at the next tick (time t_e); the trajectory clock is t - t_e - blend.
  const double t_e = tick * 0.001;
  tickAt(standingSensors(t_e));
  ASSERT_EQ(ctrl.status().state, FsmStateName::kJump);
  const long first_stance_tick = tick + std::lround(cfg.blend_duration / 0.001) - 1;
  while (tick < first_stance_tick + 7) tickAt(standingSensors(tick * 0.001));
  // Now at trajectory time 7 ms, between frame 1 (5 ms) and frame 2 (10 ms), s = 0.4. The measured hip
  // lags by 0.01 rad and moves at 0.5 rad/s.
  RobotSensors s = standingSensors(tick * 0.001);
  const int i = kFR * 3 + kHip;
  s.q[i] = -0.66 - 0.01;
  s.qd[i] = 0.5;
  tickAt(s);
  ASSERT_EQ(ctrl.status().stage, JumpStage::kStance);
  EXPECT_NEAR(cmd.q_des[i], -0.7 + 0.4 * 0.1, 1e-9);   // -0.66
  EXPECT_NEAR(cmd.tau_ff[i], 2.0 + 0.4 * 2.0, 1e-9);   // 2.8 Nm
  EXPECT_NEAR(cmd.qd_des[i], 0.3 + 0.4 * 0.3, 1e-9);   // 0.42 rad/s
  EXPECT_NEAR(cmd.kp[i], cfg.jump_stance_gains.kp[kHip], 1e-12);
  EXPECT_NEAR(cmd.kd[i], cfg.jump_stance_gains.kd[kHip], 1e-12);
  // Eq. 15 at the measured state: 2.8 + kp * 0.01 + kd * (0.42 - 0.5).
  const double expected = 2.8 + cfg.jump_stance_gains.kp[kHip] * 0.01 + cfg.jump_stance_gains.kd[kHip] * (0.42 - 0.5);
  EXPECT_NEAR(ctrl.data().tauCommandEstimate[i], expected, 1e-9);
  // Other joints hold the plan's stand.
  EXPECT_NEAR(cmd.q_des[kRL * 3 + kKnee], robot().stand_q.z(), 1e-9);
}

// --- Joint speed low-pass of the standing check -------------------------------------------------------------
TEST(JointSpeedFilter, NoiseOfOneRadPerSecondReadsStillButARealMotionPassesThrough) {
  ControllerConfig cfg = defaultConfig();
  ASSERT_NEAR(cfg.joint_speed_filter_time_constant, 0.02, 1e-12);
  ASSERT_NEAR(cfg.standing_max_joint_speed, 1.0, 1e-12);
  LegController legs(robot(), cfg);
  std::mt19937 rng(7);
  std::normal_distribution<double> noise(0.0, 1.0);
  RobotSensors s;
  s.q = robot().standJointVector();
  double raw_max = 0, filtered_max = 0;
  for (int k = 0; k < 1000; ++k) {  // 1 s at 1 kHz, white noise of 1 rad/s on every joint speed
    for (double& v : s.qd) v = noise(rng);
    legs.updateData(s);
    for (int leg = 0; leg < kNumLegs; ++leg) {
      raw_max = std::max(raw_max, legs.datas[leg].qd.cwiseAbs().maxCoeff());
      if (k >= 100) filtered_max = std::max(filtered_max, legs.qdFiltered[leg].cwiseAbs().maxCoeff());
    }
  }
  EXPECT_GT(raw_max, 3.0);          // a raw check would never pass
  EXPECT_LT(filtered_max, 0.8);     // std sqrt(dt / (2 tc)) = 0.16 of the noise: under the 1 rad/s check
  for (double& v : s.qd) v = 3.0;   // a real 3 rad/s motion: above the threshold within 2 time constants
  for (int k = 0; k < 40; ++k) legs.updateData(s);
  EXPECT_GT(legs.qdFiltered[kRL][kKnee], 2.5);
  s.qd[0] = std::nan("");           // a NaN reading passes once (the FSM faults on it), then the filter restarts
  legs.updateData(s);
  EXPECT_TRUE(std::isnan(legs.qdFiltered[kFR][0]));
  s.qd[0] = 0.5;
  legs.updateData(s);
  EXPECT_DOUBLE_EQ(legs.qdFiltered[kFR][0], 0.5);
}

// --- Landing posture signs --------------------------------------------------------------------------------
struct PostureFixture {
  PostureFixture() : cfg(defaultConfig()), legs(robot(), cfg), est(robot(), cfg) {
    data.model = &robot();
    data.config = &cfg;
    data.legController = &legs;
    data.stateEstimator = &est;
  }
  JointVector posture(const Quat& orientation, const Vec3& v_W, const Vec3& omega_W = Vec3::Zero(),
                      double attitude_lead = 0.0, double trailing_raise = 0.0) {
    RobotSensors s;
    s.q = robot().standJointVector();
    s.orientation = orientation;
    s.gyro_B = orientation.toRotationMatrix().transpose() * omega_W;
    legs.updateData(s);
    est.update(s, legs);
    JointVector q{};
    LandingAim aim;
    aim.velocity_W = v_W;
    aim.attitude_lead_time = attitude_lead;
    aim.trailing_raise = trailing_raise;
    aim.trailing_level_gain = trailing_level_gain;
    landingPosture(data, aim, &q);
    return q;
  }
  ControllerConfig cfg;
  LegController legs;
  StateEstimator est;
  ControlFSMData data;
  double trailing_level_gain = 0.0;  // LandingAim's, for the postures above
};

TEST(LandingPosture, FeetAheadInTheDirectionOfTravelKneesStraighterThanStand) {
  PostureFixture f;
  f.cfg.landing_feet_at_stand_footprint = false;  // the configured hips and knee (stand footprint: below)
  f.cfg.landing_capture_gain = 0.0;    // the linear term alone here (capture point: next test)
  f.cfg.landing_velocity_gain = 0.05;  // m per m/s
  f.cfg.landing_max_foot_shift = 0.10;
  const LegKinematics kin(robot());
  const JointVector still = f.posture(Quat::Identity(), Vec3::Zero());
  const JointVector forward = f.posture(Quat::Identity(), Vec3(1.5, 0, -1.0));
  for (int leg = 0; leg < kNumLegs; ++leg) {
    const Vec3 qs(still[leg * 3], still[leg * 3 + 1], still[leg * 3 + 2]);
    const Vec3 qf(forward[leg * 3], forward[leg * 3 + 1], forward[leg * 3 + 2]);
    const double stand_hip = robot().stand_q.y();
    EXPECT_NEAR(qs.z(), f.cfg.landing_knee, 1e-6) << legName(leg);
    EXPECT_LT(qs.z(), robot().stand_q.z()) << "landing knees straighter than the stand, " << legName(leg);
    if (frontSign(leg) > 0) {
      EXPECT_GT(qs.y(), stand_hip) << "front feet forward, " << legName(leg);
    }
    // Moving forward at 1.5 m/s: feet 0.05 x 1.5 = 0.075 m further forward (+x in B), level trunk.
    EXPECT_NEAR(kin.footInBody(leg, qf).x() - kin.footInBody(leg, qs).x(), 0.075, 1e-6) << legName(leg);
    EXPECT_NEAR(qf.x(), qs.x(), 1e-6) << "no sideways travel, no ab/ad change, " << legName(leg);
  }
  // Moving left (+y): feet shift to +y.
  const JointVector left = f.posture(Quat::Identity(), Vec3(0, 1.0, 0));
  for (int leg = 0; leg < kNumLegs; ++leg) {
    const Vec3 ql(left[leg * 3], left[leg * 3 + 1], left[leg * 3 + 2]);
    const Vec3 qs(still[leg * 3], still[leg * 3 + 1], still[leg * 3 + 2]);
    EXPECT_NEAR(kin.footInBody(leg, ql).y() - kin.footInBody(leg, qs).y(), 0.05, 1e-6) << legName(leg);
  }
  // Fast travel: the shift is bounded by landing_max_foot_shift.
  const JointVector fast = f.posture(Quat::Identity(), Vec3(5.0, 0, 0));
  const Vec3 qfast(fast[0], fast[1], fast[2]), qstill(still[0], still[1], still[2]);
  EXPECT_NEAR(kin.footInBody(kFR, qfast).x() - kin.footInBody(kFR, qstill).x(), 0.10, 1e-6);
}

// A front flip turns nose-down (+y in W): the rear hips rise with the rotation, so the rear (trailing) feet are
// held higher and the front feet are left alone; a back flip (-y) swaps them; a roll rate raises one side.
TEST(LandingPosture, TrailingFeetOfARotationHeldHigher) {
  PostureFixture f;
  const LegKinematics kin(robot());
  const double raise = 0.03;
  auto footZ = [&](const JointVector& q, int leg) {
    return kin.footInBody(leg, Vec3(q[leg * 3], q[leg * 3 + 1], q[leg * 3 + 2])).z();
  };
  const Vec3 front_flip(0, 11.0, 0), back_flip(0, -11.0, 0), left_flip(-11.0, 0, 0);
  const JointVector still = f.posture(Quat::Identity(), Vec3::Zero(), front_flip, 0.0, 0.0);
  const JointVector ff = f.posture(Quat::Identity(), Vec3::Zero(), front_flip, 0.0, raise);
  const JointVector bf = f.posture(Quat::Identity(), Vec3::Zero(), back_flip, 0.0, raise);
  const JointVector lf = f.posture(Quat::Identity(), Vec3::Zero(), left_flip, 0.0, raise);
  for (int leg = 0; leg < kNumLegs; ++leg) {
    const double rear = frontSign(leg) < 0 ? raise : 0.0, front = raise - rear;
    EXPECT_NEAR(footZ(ff, leg) - footZ(still, leg), rear, 1e-6) << "front flip, " << legName(leg);
    EXPECT_NEAR(footZ(bf, leg) - footZ(still, leg), front, 1e-6) << "back flip, " << legName(leg);
    // Rolling left (-x rate): the right hips (y < 0) rise.
    EXPECT_NEAR(footZ(lf, leg) - footZ(still, leg), sideSign(leg) < 0 ? raise : 0.0, 1e-6) << legName(leg);
  }
}

TEST(LandingPosture, TrailingFeetOfAnUnderRotatedFlipRaisedByPartOfTheirHipsDrop) {
  // A back flip 0.3 rad short of its turn (nose down, still turning nose-up): the front hips, trailing, sit
  // 0.19 sin 0.3 = 5.6 cm below B. With the level gain g their feet go up by g x that drop (at most the raise
  // again) on top of the raise (world z); the rear (leading) feet do not move.
  PostureFixture f;
  const LegKinematics kin(robot());
  const Quat under_rotated(Eigen::AngleAxisd(0.3, Vec3::UnitY()));
  const Mat3 R = under_rotated.toRotationMatrix();
  const Vec3 back_flip(0, -11.0, 0);
  auto footZ_W = [&](const JointVector& q, int leg) { return (R * kin.footInBody(leg, legJoints(q, leg))).z(); };
  const JointVector raised = f.posture(under_rotated, Vec3::Zero(), back_flip, 0.0, 0.03);
  f.trailing_level_gain = 0.5;
  const JointVector levelled = f.posture(under_rotated, Vec3::Zero(), back_flip, 0.0, 0.03);
  for (int leg = 0; leg < kNumLegs; ++leg) {
    const double drop = -(R * robot().hipOffset(leg)).z();
    const double expected = frontSign(leg) > 0 ? 0.5 * drop : 0.0;
    if (frontSign(leg) > 0) {
      EXPECT_GT(drop, 0.05);
    }
    EXPECT_NEAR(footZ_W(levelled, leg) - footZ_W(raised, leg), expected, 1e-6) << legName(leg);
  }
  // The whole drop (5.6 cm) would be more than the raise again: the extra is capped at the raise (3 cm).
  f.trailing_level_gain = 1.0;
  const JointVector capped = f.posture(under_rotated, Vec3::Zero(), back_flip, 0.0, 0.03);
  EXPECT_NEAR(footZ_W(capped, kFR) - footZ_W(raised, kFR), 0.03, 1e-6);
}

TEST(LandingPosture, CapturePointShiftsFeetOnlyWhereTheFootprintFallsShort) {
  PostureFixture f;
  f.cfg.landing_feet_at_stand_footprint = false;
  f.cfg.landing_velocity_gain = 0.0;
  f.cfg.landing_capture_gain = 1.0;
  f.cfg.landing_capture_reach_factor = 1.0;
  f.cfg.landing_max_foot_shift = 0.2;
  const LegKinematics kin(robot());
  const JointVector still = f.posture(Quat::Identity(), Vec3::Zero());
  const double t_cp = std::sqrt(robot().standHeight() / robot().gravity);  // ~0.177 s
  // Footprint of the landing posture around the CoM (B): the left feet's y and the front feet's x.
  const Vec3 p_fl = kin.footInBody(kFL, Vec3(still[3], still[4], still[5]));
  const Vec3 p_fr = kin.footInBody(kFR, Vec3(still[0], still[1], still[2]));
  // Sideways at 1.2 m/s: capture point 1.2 t_cp ~ 0.21 m, beyond the left feet (~0.12 m): shift the difference.
  const JointVector side = f.posture(Quat::Identity(), Vec3(0, 1.2, 0));
  const double expected_y = 1.2 * t_cp - p_fl.y();
  ASSERT_GT(expected_y, 0.05);
  for (int leg = 0; leg < kNumLegs; ++leg) {
    const Vec3 qs(still[leg * 3], still[leg * 3 + 1], still[leg * 3 + 2]);
    const Vec3 qm(side[leg * 3], side[leg * 3 + 1], side[leg * 3 + 2]);
    EXPECT_NEAR(kin.footInBody(leg, qm).y() - kin.footInBody(leg, qs).y(), expected_y, 1e-6) << legName(leg);
  }
  // Forward at 1.0 m/s: capture point ~0.18 m lies inside the long footprint (front feet ~0.22 m ahead): no shift.
  ASSERT_LT(1.0 * t_cp, p_fr.x());
  const JointVector fwd = f.posture(Quat::Identity(), Vec3(1.0, 0, 0));
  for (int i = 0; i < kNumJoints; ++i) EXPECT_NEAR(fwd[i], still[i], 1e-9);
}

TEST(LandingPosture, LegsReachAlongGravityWhenTheTrunkIsPitched) {
  PostureFixture f;
  const LegKinematics kin(robot());
  // Nose up by 0.3 rad (negative pitch about +y, as a back flip still short of its last 0.3 rad).
  const Quat nose_up(Eigen::AngleAxisd(-0.3, Vec3::UnitY()));
  const JointVector level = f.posture(Quat::Identity(), Vec3::Zero());
  const JointVector pitched = f.posture(nose_up, Vec3::Zero());
  const Mat3 R = nose_up.toRotationMatrix();
  for (int leg = 0; leg < kNumLegs; ++leg) {
    const Vec3 pl = kin.footInBody(leg, Vec3(level[leg * 3], level[leg * 3 + 1], level[leg * 3 + 2]));
    const Vec3 pp = kin.footInBody(leg, Vec3(pitched[leg * 3], pitched[leg * 3 + 1], pitched[leg * 3 + 2]));
    // Seen in the world, each pitched leg equals the level one: the foot below its hip along gravity.
    const Vec3 hip = robot().hipOffset(leg);
    EXPECT_NEAR((R * (pp - hip) - (pl - hip)).norm(), 0.0, 1e-6) << legName(leg);
    // Nose up, the world vertical points to -x in B: the hips swing the feet back (smaller hip angle).
    EXPECT_LT(pitched[leg * 3 + 1], level[leg * 3 + 1]) << legName(leg);
  }
}

TEST(LandingPosture, StandFootprintKeepsTheStandFeetLowered) {
  PostureFixture f;
  f.cfg.landing_feet_at_stand_footprint = true;
  f.cfg.landing_foot_extension = 0.04;
  f.cfg.landing_velocity_gain = 0.0;
  f.cfg.landing_capture_gain = 0.0;
  const LegKinematics kin(robot());
  const JointVector q = f.posture(Quat::Identity(), Vec3::Zero());
  for (int leg = 0; leg < kNumLegs; ++leg) {
    const Vec3 p = kin.footInBody(leg, Vec3(q[leg * 3], q[leg * 3 + 1], q[leg * 3 + 2]));
    const Vec3 p_stand = kin.footInBody(leg, robot().standJointAngles(leg));
    EXPECT_NEAR(p.x(), p_stand.x(), 1e-6) << legName(leg);
    EXPECT_NEAR(p.y(), p_stand.y(), 1e-6) << legName(leg);
    EXPECT_NEAR(p.z(), p_stand.z() - 0.04, 1e-6) << "4 cm lower than the stand, " << legName(leg);
    EXPECT_LT(q[leg * 3 + kKnee], robot().stand_q.z()) << "straighter knee, " << legName(leg);
  }
}

TEST(LandingPosture, AttitudeLeadPlacesTheLegsForTheAttitudeAhead) {
  // Nose up 0.3 rad, rotating nose-down (+y, a front flip finishing) at 10 rad/s: 30 ms ahead the trunk is level,
  // so the posture with a 30 ms lead is the level one; without a lead it is the nose-up one.
  PostureFixture f;
  const Quat nose_up(Eigen::AngleAxisd(-0.3, Vec3::UnitY()));
  const Vec3 omega_W(0, 10.0, 0);
  const JointVector level = f.posture(Quat::Identity(), Vec3::Zero());
  const JointVector led = f.posture(nose_up, Vec3::Zero(), omega_W, 0.03);
  const JointVector unled = f.posture(nose_up, Vec3::Zero(), omega_W, 0.0);
  for (int i = 0; i < kNumJoints; ++i) EXPECT_NEAR(led[i], level[i], 1e-6) << i;
  EXPECT_GT(std::abs(unled[kFR * 3 + kHip] - level[kFR * 3 + kHip]), 0.1);
}

}  // namespace
}  // namespace jump::fsm
