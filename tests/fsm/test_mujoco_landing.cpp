// The controller in MuJoCo (sim/, built only when jump::sim exists): on the sim's analytic hop the jump
// state detects touchdown from the measured leg state within a few milliseconds of the first real foot
// contact, lands without any non-foot contact, and hands back to BalanceStand upright, at 1 kHz and 500 Hz.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>

#include "jump_fsm/jump_controller.h"
#include "jump_sim/hop_trajectory.h"
#include "jump_sim/mujoco_bridge.h"
#include "jump_sim/mujoco_plant.h"
#include "jump_sim/sim_config.h"

namespace jump::fsm {
namespace {

struct Landing {
  double contact = -1, detect = -1;  // s since the jump state was entered
  int non_foot = 0;
  double final_tilt = 0;
  JumpStatus status;
};

Landing hop(double rate_hz, double distance, double lift) {
  const RobotModel robot = loadRobotModel(defaultRobotConfigPath());
  const sim::SimConfig sc = sim::loadSimConfig(sim::defaultSimConfigPath());
  sim::HopSpec spec;
  spec.distance = distance;
  spec.lift_velocity = lift;
  const JumpTask task = sim::hopTask(spec);
  LibraryEntry e;
  e.id = "hop";
  e.task = task;
  e.feasible = true;
  const TrajectoryLibrary lib = TrajectoryLibrary::fromEntries({e}, {sim::makeHopTrajectory(robot, spec)});
  ControllerConfig cfg = loadControllerConfig(defaultControllerConfigPath());
  cfg.control_rate_hz = rate_hz;
  cfg.allow_uncertified = true;  // the sim's analytic hop is not a certified library entry
  auto plant = std::make_shared<sim::MujocoPlant>(robot, sc, &task);
  auto bridge = sim::makeMujocoBridge(plant);
  JumpController ctrl(robot, cfg, &lib);
  std::string why;
  EXPECT_TRUE(ctrl.requestControlMode(ControlMode::kStandUp, &why)) << why;
  runControlLoop(*bridge, ctrl, ctrl.dt(), std::lround(1.8 * rate_hz));
  EXPECT_TRUE(ctrl.requestJump(task, 1, &why)) << why;
  Landing r;
  double t_entry = -1;
  bool airborne = false;
  for (long k = 0; k < std::lround(2.5 * rate_hz); ++k) {
    runControlLoop(*bridge, ctrl, ctrl.dt(), 1);
    const JumpStatus s = ctrl.status();
    const sim::PlantState p = plant->state();
    if (s.state == FsmStateName::kJump && t_entry < 0) t_entry = p.time - ctrl.dt();
    int feet = 0;
    for (bool c : p.foot_contact) feet += c;
    if (t_entry >= 0 && feet == 0) airborne = true;
    if (airborne && r.contact < 0 && feet > 0) r.contact = p.time - t_entry;
    if (s.state == FsmStateName::kJump && s.touchdown_detected && r.detect < 0) r.detect = s.touchdown_time;
    r.non_foot = std::max(r.non_foot, p.non_foot_contact_count);
  }
  r.status = ctrl.status();
  const Mat3 R = plant->state().base_quat.toRotationMatrix();
  r.final_tilt = std::acos(std::min(1.0, R(2, 2)));
  return r;
}

class MujocoLanding : public ::testing::TestWithParam<double> {};

TEST_P(MujocoLanding, TouchdownDetectedWithinMillisecondsAndLandsUpright) {
  const double rate = GetParam();
  const Landing r = hop(rate, 0.2, 1.4);
  ASSERT_GT(r.contact, 0) << "the robot never left and re-touched the ground";
  ASSERT_GT(r.detect, 0) << "touchdown never detected from the legs";
  EXPECT_GE(r.detect, r.contact - 1e-9) << "detected before any foot touched";
  // The hop touches down ~70 ms before its plan, just before the cues arm (untuck done): up to ~8 ms.
  EXPECT_LE(r.detect - r.contact, 0.010) << "detection lag";
  EXPECT_EQ(r.non_foot, 0);
  EXPECT_EQ(r.status.state, FsmStateName::kBalanceStand) << r.status.fault;
  EXPECT_EQ(r.status.jumps_completed, 1u);
  EXPECT_LT(r.final_tilt, 0.05);
}

INSTANTIATE_TEST_SUITE_P(Rates, MujocoLanding, ::testing::Values(1000.0, 500.0),
                         [](const ::testing::TestParamInfo<double>& i) { return std::to_string(static_cast<int>(i.param)) + "Hz"; });

}  // namespace
}  // namespace jump::fsm
