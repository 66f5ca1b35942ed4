// A stop sent mid-flight of a back flip in MuJoCo, through the controller process's LCM path (an fsm_command
// on the fsm_command channel of an in-process LCM): the stop is latched, the flip lands on its feet and the
// robot then goes to damping, never passive (docs/controller.md, "Stops during a jump").
#include <gtest/gtest.h>

#include "jump/showcase_tasks.h"
#include "stop_run.h"

#ifndef JUMP_SIM_TEST_DATA
#define JUMP_SIM_TEST_DATA "tests/sim/data"
#endif

namespace jump::sim::stoptest {
namespace {

TEST(SimStopDuringJump, PassiveSentMidFlightOfABackFlipLandsOnItsFeetThenDamps) {
  const RobotModel robot = loadRobotModel(defaultRobotConfigPath());
  const SimConfig sim = loadSimConfig(defaultSimConfigPath());
  const JumpTask task = *showcaseTask("back_flip");
  const Trajectory plan = readTrajectory(std::string(JUMP_SIM_TEST_DATA) + "/back_flip.traj");
  StopRunOptions o;
  o.phase = StopPhase::kFlight;
  o.policy = StopPolicy::kShipped;
  o.stop_mode = fsm::ControlMode::kPassive;
  const StopOutcome r = runStopDuringJump(robot, sim, task, plan, o);
  ASSERT_TRUE(r.stop_sent);
  EXPECT_EQ(r.stage_at_stop, "flight");
  EXPECT_TRUE(r.stop_latched_reported) << "jump_status reports the latched stop while the jump runs";
  EXPECT_FALSE(r.passive_seen) << "PASSIVE is never entered from the jump state";
  EXPECT_EQ(r.jumps_completed, 1u) << "the flip was carried through its landing";
  EXPECT_EQ(r.final_state, "DAMPING");
  EXPECT_NE(r.fault.find("held until the landing ended"), std::string::npos) << r.fault;
  EXPECT_TRUE(r.landedOnFeet()) << "first non-foot contact " << r.first_forbidden << " " << r.first_forbidden_time
                                << " s after the stop at " << r.first_forbidden_speed << " m/s";
  // Damping then lowers it from that rest as from a stand: level, no hard hit on anything but the feet.
  EXPECT_LT(r.first_forbidden_time < 0 ? 0.0 : r.first_forbidden_speed, 1.0);
  EXPECT_LT(r.final_tilt, 0.2);
}

}  // namespace
}  // namespace jump::sim::stoptest
