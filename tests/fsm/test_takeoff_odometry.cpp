// The take-off estimate of leg odometry (fsm_states/include/jump_fsm/takeoff_odometry.h): exact on a residual that
// is a line, much less noisy than the last raw sample, and safe on bad input.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "jump_fsm/controller_config.h"
#include "jump_fsm/takeoff_odometry.h"

namespace jump::fsm {
namespace {

constexpr double kDt = 0.001;  // s, 1 kHz control
// A push's last 80 ms as planned: B rising from 0.20 m, accelerating at 25 m/s^2 (W).
double plannedZ(double t) { return 0.20 + 0.5 * 25.0 * t * t; }
double plannedVz(double t) { return 25.0 * t; }
Vec3 up(double z) { return Vec3(0, 0, z); }
// One sample whose residual is only vertical (z, vz measured against the plan's).
void addVertical(TakeoffOdometry* odo, double t, double z, double vz, double z_plan, double vz_plan) {
  odo->addSample(t, up(z), up(vz), up(z_plan), up(vz_plan));
}

TEST(TakeoffOdometry, EmptyIsInvalid) {
  TakeoffOdometry odo;
  odo.configure(0.03);
  EXPECT_FALSE(odo.estimate().valid);
}

TEST(TakeoffOdometry, ALinearResidualOnTopOfTheFastPlanIsRecoveredExactly) {
  // The multibody error grows linearly (here 0.2 m/s per 80 ms in vz, 5 mm in z): the fit of the residual
  // recovers it at the last sample although the plan itself accelerates at 25 m/s^2.
  TakeoffOdometry odo;
  odo.configure(0.03);
  const double T = 0.08;
  for (double t = 0; t <= T + 1e-12; t += kDt) {
    const double vz_err = 2.5 * t, z_err = 0.005 + 0.01 * t;
    addVertical(&odo, t, plannedZ(t) + z_err, plannedVz(t) + vz_err, plannedZ(t), plannedVz(t));
  }
  const TakeoffOdometryEstimate e = odo.estimate();
  ASSERT_TRUE(e.valid);
  EXPECT_NEAR(e.t, T, 1e-9);
  EXPECT_NEAR(e.velocity_W.z(), plannedVz(T) + 2.5 * T, 1e-9);
  EXPECT_NEAR(e.position_W.z(), plannedZ(T) + 0.005 + 0.01 * T, 1e-9);
}

TEST(TakeoffOdometry, HorizontalResidualsAreFittedAndReportedAsErrors) {
  // A push that leaves 0.1 m/s slow forward and drifts sideways: the errors against the plan come out per axis
  // (the landing corrects the touchdown point with them).
  TakeoffOdometry odo;
  odo.configure(0.03);
  const double T = 0.08;
  for (double t = 0; t <= T + 1e-12; t += kDt) {
    const Vec3 p_plan(0.3 * t, 0, plannedZ(t)), v_plan(0.3, 0, plannedVz(t));
    const Vec3 p_err(-0.02 - 0.1 * t, 0.004, 0), v_err(-0.1, 0.05, 0);
    odo.addSample(t, p_plan + p_err, v_plan + v_err, p_plan, v_plan);
  }
  const TakeoffOdometryEstimate e = odo.estimate();
  ASSERT_TRUE(e.valid);
  EXPECT_NEAR(e.position_error_W.x(), -0.02 - 0.1 * T, 1e-9);
  EXPECT_NEAR(e.position_error_W.y(), 0.004, 1e-9);
  EXPECT_NEAR(e.velocity_error_W.x(), -0.1, 1e-9);
  EXPECT_NEAR(e.velocity_error_W.y(), 0.05, 1e-9);
  EXPECT_NEAR(e.velocity_W.x(), 0.2, 1e-9);
  EXPECT_NEAR(e.position_W.x(), 0.3 * T - 0.02 - 0.1 * T, 1e-9);
}

TEST(TakeoffOdometry, TheFitCutsVelocityNoiseWellBelowOneRawSample) {
  // White noise of 0.1 m/s on the odometry's vz (encoder velocity noise through J(q)), 400 seeded pushes: the
  // fitted take-off speed's RMS error is about sqrt(4 / N) of one sample's (N = 31 samples in 30 ms: 0.36).
  double sq_fit = 0, sq_raw = 0;
  const int kRuns = 400;
  for (int run = 0; run < kRuns; ++run) {
    std::mt19937 rng(1000 + run);
    std::normal_distribution<double> noise(0.0, 0.1);
    TakeoffOdometry odo;
    odo.configure(0.03);
    double raw = 0;
    const double T = 0.08;
    for (int k = 0; k <= 80; ++k) {
      const double t = k * kDt;
      raw = plannedVz(t) + 0.3 + noise(rng);  // 0.3 m/s faster than planned, constant
      addVertical(&odo, t, plannedZ(t), raw, plannedZ(t), plannedVz(t));
    }
    const double truth = plannedVz(T) + 0.3;
    sq_fit += std::pow(odo.estimate().velocity_W.z() - truth, 2);
    sq_raw += std::pow(raw - truth, 2);
  }
  const double rms_fit = std::sqrt(sq_fit / kRuns), rms_raw = std::sqrt(sq_raw / kRuns);
  EXPECT_NEAR(rms_raw, 0.1, 0.01);
  EXPECT_LT(rms_fit, 0.45 * rms_raw) << "fit " << rms_fit << " raw " << rms_raw;
}

TEST(TakeoffOdometry, WindowZeroIsTheLastRawSample) {
  TakeoffOdometry odo;
  odo.configure(0.0);
  addVertical(&odo, 0.000, 0.20, 1.0, 0.20, 1.0);
  addVertical(&odo, 0.001, 0.21, 1.7, 0.20, 1.1);
  const TakeoffOdometryEstimate e = odo.estimate();
  EXPECT_DOUBLE_EQ(e.position_W.z(), 0.21);
  EXPECT_DOUBLE_EQ(e.velocity_W.z(), 1.7);
  EXPECT_DOUBLE_EQ(e.t, 0.001);
}

TEST(TakeoffOdometry, NonFiniteSamplesAreDroppedAndOldSamplesOutsideTheRingForgotten) {
  TakeoffOdometry odo;
  odo.configure(1.0);  // a window longer than the ring: only the newest kCapacity samples count
  // Residual 0.5 m/s for the first samples, then kCapacity samples of exactly 0.
  for (int k = 0; k < 50; ++k) addVertical(&odo, k * kDt, 0.2, 1.5, 0.2, 1.0);
  for (int k = 50; k < 50 + TakeoffOdometry::kCapacity; ++k) addVertical(&odo, k * kDt, 0.2, 1.0, 0.2, 1.0);
  addVertical(&odo, 1.0, std::nan(""), 1.0, 0.2, 1.0);
  addVertical(&odo, 1.0, 0.2, INFINITY, 0.2, 1.0);
  const TakeoffOdometryEstimate e = odo.estimate();
  ASSERT_TRUE(e.valid);
  EXPECT_NEAR(e.velocity_W.z(), 1.0, 1e-12);
  EXPECT_NEAR(e.t, (49 + TakeoffOdometry::kCapacity) * kDt, 1e-12);
}

TEST(TakeoffOdometry, ResetForgetsThePreviousJump) {
  TakeoffOdometry odo;
  odo.configure(0.03);
  addVertical(&odo, 0.0, 0.2, 1.0, 0.2, 1.0);
  odo.reset();
  EXPECT_FALSE(odo.estimate().valid);
}

TEST(TakeoffOdometry, AWindowTooLongForTheRingAtTheControlRateIsRefused) {
  ControllerConfig c = loadControllerConfig(defaultControllerConfigPath());
  EXPECT_EQ(validateControllerConfig(c), "");
  c.leg_odometry_fit_window = 0.1;  // 100 samples at 1 kHz fit
  c.control_rate_hz = 1000;
  EXPECT_EQ(validateControllerConfig(c), "");
  c.control_rate_hz = 2000;  // 200 do not
  EXPECT_NE(validateControllerConfig(c).find("leg_odometry_fit_window"), std::string::npos);
}

}  // namespace
}  // namespace jump::fsm
