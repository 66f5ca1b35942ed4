// End to end on the test back end: lying -> stand up -> balance -> jump -> touchdown detected -> landing ->
// balance stand again, at 1 kHz and at 500 Hz.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "fsm_test_support.h"

namespace jump::fsm {
namespace {
using namespace jump::fsm::testing;

struct JumpRun {
  double max_height = 0;
  double min_contacts_time = 0;  // s with no foot on the ground
  bool trunk_touched_after_stand = false;
  JumpStatus final_status;
  Vec3 final_pos;
  double max_abs_tau_ff = 0;
  double knee_kp_at_touchdown = -1;  // Nm/rad, first landing tick
  double knee_kp_after_ramp = -1;    // Nm/rad, 0.15 s later
};

JumpRun standAndJump(double rate_hz, double distance) {
  ControllerConfig cfg = defaultConfig();
  cfg.control_rate_hz = rate_hz;
  TestRobotBridge bridge(robot());
  JumpController ctrl(robot(), cfg, &syntheticLibrary());
  JumpRun r;
  EXPECT_TRUE(standUp(bridge, ctrl)) << ctrl.status().last_refusal;
  const Vec3 start = bridge.bodyPositionW();
  EXPECT_NEAR(start.z(), robot().standHeight(), 0.02);
  std::string why;
  EXPECT_TRUE(ctrl.requestJump(frontJump(distance), 1, &why)) << why;
  const double dt = ctrl.dt();
  double t_landing = -1;
  for (double t = 0; t < 2.5; t += dt) {
    runControlLoop(bridge, ctrl, dt, 1);
    const JumpStatus st = ctrl.status();
    if (st.stage == JumpStage::kLanding && t_landing < 0) {
      t_landing = t;
      r.knee_kp_at_touchdown = bridge.lastCommands().kp[kFR * 3 + kKnee];
    }
    if (t_landing >= 0 && r.knee_kp_after_ramp < 0 && t - t_landing >= 0.15 - 1e-9)
      r.knee_kp_after_ramp = bridge.lastCommands().kp[kFR * 3 + kKnee];
    r.max_height = std::max(r.max_height, bridge.bodyPositionW().z());
    if (bridge.feetInContact() == 0) r.min_contacts_time += dt;
    r.trunk_touched_after_stand |= bridge.trunkTouching();
    for (double v : bridge.lastCommands().tau_ff) r.max_abs_tau_ff = std::max(r.max_abs_tau_ff, std::abs(v));
  }
  r.final_status = ctrl.status();
  r.final_pos = bridge.bodyPositionW() - start;
  std::printf("rate %.0f Hz: touchdown %.3f s (planned %.3f), detected %d, flight %.3f s, apex %.3f m, final dx %.3f m\n", rate_hz,
              r.final_status.touchdown_time, r.final_status.planned_touchdown_time, r.final_status.touchdown_detected,
              r.min_contacts_time, r.max_height, r.final_pos.x());
  return r;
}

TEST(JumpEndToEnd, StandsJumpsLandsAndStandsAgainAt1kHz) {
  const JumpRun r = standAndJump(1000.0, 0.2);
  const JumpStatus& s = r.final_status;
  EXPECT_EQ(s.state, FsmStateName::kBalanceStand) << s.fault << " / " << s.last_refusal;
  EXPECT_EQ(s.jumps_completed, 1u);
  EXPECT_TRUE(s.touchdown_detected) << "touchdown must come from the measured leg state";
  EXPECT_NEAR(s.touchdown_time, s.planned_touchdown_time, 0.06);
  EXPECT_EQ(s.selected_entry, "synthetic_front_20");
  EXPECT_GT(r.min_contacts_time, 0.1) << "the robot must really fly";
  EXPECT_GT(r.max_height, robot().standHeight() + 0.05);
  EXPECT_FALSE(r.trunk_touched_after_stand);
  EXPECT_GT(r.final_pos.x(), 0.05) << "a front jump moves forward (+x)";
  EXPECT_LE(r.max_abs_tau_ff, 24.0 + 1e-9);
  EXPECT_TRUE(s.fault.empty()) << s.fault;
  // Landing gains: the paper's knee kp 45 x landing_gains_scale, starting at landing_initial_stiffness of it.
  const ControllerConfig c = defaultConfig();
  const double kp_full = c.landing_gains.kp[kKnee] * c.landing_gains_scale;
  EXPECT_NEAR(r.knee_kp_at_touchdown, kp_full * c.landing_initial_stiffness, kp_full * 0.05);
  EXPECT_NEAR(r.knee_kp_after_ramp, kp_full, 1e-9);
}

TEST(JumpEndToEnd, SameJumpAt500Hz) {
  const JumpRun r = standAndJump(500.0, 0.2);
  EXPECT_EQ(r.final_status.state, FsmStateName::kBalanceStand) << r.final_status.fault;
  EXPECT_EQ(r.final_status.jumps_completed, 1u);
  EXPECT_TRUE(r.final_status.touchdown_detected);
  EXPECT_NEAR(r.final_status.touchdown_time, r.final_status.planned_touchdown_time, 0.06);
  EXPECT_GT(r.min_contacts_time, 0.1);
}

}  // namespace
}  // namespace jump::fsm
