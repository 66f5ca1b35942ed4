// Bad jump commands are refused with a reason and change nothing: unknown family, out-of-range targets,
// NaN, stale or repeated sequence numbers, a request in flight, a flood of messages; refusals when not
// standing, when no entry fits, when only uncertified entries exist and the config forbids them.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "fsm_test_support.h"

namespace jump::fsm {
namespace {
using namespace jump::fsm::testing;

class JumpCommands : public ::testing::Test {
 protected:
  JumpCommands() : bridge(robot()), ctrl(robot(), defaultConfig(), &syntheticLibrary()) {}
  void SetUp() override { ASSERT_TRUE(standUp(bridge, ctrl)); }
  // A refused request: false, the reason contains `expect`, the state stays BalanceStand after a tick, the
  // commands a tick later are the stand's.
  void expectRefused(const JumpTask& task, uint32_t seq, const std::string& expect) {
    const JumpStatus before = ctrl.status();
    std::string why;
    EXPECT_FALSE(ctrl.requestJump(task, seq, &why));
    EXPECT_NE(why.find(expect), std::string::npos) << "reason: " << why;
    const JumpStatus after = ctrl.status();
    EXPECT_EQ(after.last_refusal, why);
    EXPECT_EQ(after.refused_sequence, seq);
    EXPECT_EQ(after.requests_refused, before.requests_refused + 1);
    EXPECT_EQ(after.accepted_sequence, before.accepted_sequence);
    EXPECT_EQ(after.control_mode, before.control_mode);
    runFor(bridge, ctrl, 0.01);
    EXPECT_EQ(ctrl.status().state, FsmStateName::kBalanceStand);
    EXPECT_EQ(ctrl.status().stage, JumpStage::kIdle);
  }
  TestRobotBridge bridge;
  JumpController ctrl;
};

TEST_F(JumpCommands, UnknownFamily) {
  JumpTask t = frontJump(0.2);
  t.family = static_cast<JumpFamily>(42);
  expectRefused(t, 1, "unknown family");
  t.family = static_cast<JumpFamily>(-1);
  expectRefused(t, 2, "unknown family");
}

TEST_F(JumpCommands, NaNAndInfinity) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  JumpTask t = frontJump(nan);
  expectRefused(t, 1, "finite");
  t = frontJump(0.2);
  t.rotation = std::numeric_limits<double>::infinity();
  expectRefused(t, 2, "finite");
  t = frontJump(0.2);
  t.num_obstacles = 1;
  t.obstacles[0].start = 0.1;
  t.obstacles[0].end = 0.2;
  t.obstacles[0].height = nan;
  expectRefused(t, 3, "finite");
}

TEST_F(JumpCommands, OutOfRangeTargets) {
  expectRefused(frontJump(2.0), 1, "distance");
  JumpTask t = defaultTask(JumpFamily::kBackFlip);
  t.rotation = -9.0;
  expectRefused(t, 2, "rotation");
  t = frontJump(0.2);
  t.landing_height = 0.8;
  expectRefused(t, 3, "landing height");
  // Sign conventions (jump::validateTask): a front jump backwards, a back flip the wrong way round.
  expectRefused(frontJump(-0.2), 4, "positive distance");
  t = defaultTask(JumpFamily::kBackFlip);
  t.rotation = 2 * M_PI;
  expectRefused(t, 5, "negative pitch");
  t = frontJump(0.2);
  t.num_obstacles = 9;
  expectRefused(t, 6, "obstacles");
}

TEST_F(JumpCommands, StaleAndRepeatedSequenceNumbers) {
  std::string why;
  ASSERT_TRUE(ctrl.requestJump(frontJump(0.2), 10, &why)) << why;
  runFor(bridge, ctrl, 2.0);
  ASSERT_EQ(ctrl.status().jumps_completed, 1u);
  ASSERT_EQ(ctrl.status().state, FsmStateName::kBalanceStand);
  expectRefused(frontJump(0.2), 10, "repeated sequence");
  expectRefused(frontJump(0.2), 3, "stale");
  EXPECT_EQ(ctrl.status().accepted_sequence, 10u);
  EXPECT_EQ(ctrl.status().jumps_completed, 1u);
  // A refused one still uses its number up: replaying it is stale.
  expectRefused(frontJump(2.0), 11, "distance");
  expectRefused(frontJump(0.2), 11, "repeated sequence");
  EXPECT_TRUE(ctrl.requestJump(frontJump(0.2), 12, &why)) << why;
}

TEST_F(JumpCommands, RequestInFlightIsRefusedAndChangesNothing) {
  std::string why;
  ASSERT_TRUE(ctrl.requestJump(frontJump(0.2), 1, &why)) << why;
  EXPECT_FALSE(ctrl.requestJump(frontJump(0.3), 2, &why));
  EXPECT_NE(why.find("pending or in progress"), std::string::npos) << why;
  runFor(bridge, ctrl, 0.5);  // in flight
  ASSERT_EQ(ctrl.status().stage, JumpStage::kFlight);
  EXPECT_FALSE(ctrl.requestJump(frontJump(0.3), 3, &why));
  EXPECT_NE(why.find("pending or in progress"), std::string::npos) << why;
  EXPECT_EQ(ctrl.status().selected_entry, "synthetic_front_20") << "the flight's entry is kept";
  runFor(bridge, ctrl, 1.5);
  EXPECT_EQ(ctrl.status().jumps_completed, 1u);
  EXPECT_EQ(ctrl.status().accepted_sequence, 1u);
}

TEST_F(JumpCommands, BalanceStandRequestCancelsAnAcceptedJumpAndTheNextOneIsAccepted) {
  // A jump and a (retried) balance_stand handled in one LCM poll: the stand wins, the jump is cancelled, and
  // it leaves nothing behind (a pending flag left set would refuse every later jump as "already pending").
  std::string why;
  ASSERT_TRUE(ctrl.requestJump(frontJump(0.2), 1, &why)) << why;
  ASSERT_TRUE(ctrl.requestControlMode(ControlMode::kBalanceStand, &why)) << why;
  runFor(bridge, ctrl, 0.5);
  EXPECT_EQ(ctrl.status().state, FsmStateName::kBalanceStand);
  EXPECT_EQ(ctrl.status().jumps_completed, 0u);
  ASSERT_TRUE(ctrl.requestJump(frontJump(0.2), 2, &why)) << why;
  runFor(bridge, ctrl, 2.0);
  EXPECT_EQ(ctrl.status().jumps_completed, 1u);
  EXPECT_EQ(ctrl.status().accepted_sequence, 2u);
}

TEST_F(JumpCommands, FloodOfMessagesInFlightIsBoundedAndHarmless) {
  std::string why;
  ASSERT_TRUE(ctrl.requestJump(frontJump(0.2), 1, &why)) << why;
  runFor(bridge, ctrl, 0.45);
  // 100 000 requests between two ticks (valid, invalid, stale): all refused, none queued.
  uint32_t seq = 2;
  for (int i = 0; i < 100000; ++i) {
    JumpTask t = frontJump((i % 3 == 0) ? std::numeric_limits<double>::quiet_NaN() : 0.1 + 0.0001 * (i % 100));
    ctrl.requestJump(t, (i % 5 == 0) ? 1 : seq++, &why);
  }
  const JumpStatus s = ctrl.status();
  EXPECT_EQ(s.requests_accepted, 1u);
  EXPECT_EQ(s.requests_refused, 100000u);
  runFor(bridge, ctrl, 1.6);
  EXPECT_EQ(ctrl.status().jumps_completed, 1u);
  EXPECT_EQ(ctrl.status().state, FsmStateName::kBalanceStand) << ctrl.status().fault;
  // After the flood the next valid request is served normally.
  EXPECT_TRUE(ctrl.requestJump(frontJump(0.2), seq, &why)) << why;
}

TEST_F(JumpCommands, NoEntryFitsIsRefused) {
  expectRefused(defaultTask(JumpFamily::kBackFlip), 1, "no library entry fits");
  JumpTask far = frontJump(1.2);
  expectRefused(far, 2, "too far");
}

TEST(JumpCommandsState, RefusedWhenNotStanding) {
  TestRobotBridge bridge(robot());
  JumpController ctrl(robot(), defaultConfig(), &syntheticLibrary());
  std::string why;
  EXPECT_FALSE(ctrl.requestJump(frontJump(0.2), 1, &why));
  EXPECT_NE(why.find("not standing"), std::string::npos) << why;
  ASSERT_TRUE(ctrl.requestControlMode(ControlMode::kStandUp, &why));
  runFor(bridge, ctrl, 0.5);
  EXPECT_FALSE(ctrl.requestJump(frontJump(0.2), 2, &why));
  EXPECT_NE(why.find("not standing"), std::string::npos) << why;
  runFor(bridge, ctrl, 0.6);
  EXPECT_EQ(ctrl.status().state, FsmStateName::kBalanceStand);
  EXPECT_FALSE(ctrl.requestJump(frontJump(0.2), 3, &why)) << "balance stand must hold still first";
}

TEST(JumpCommandsState, NoLibraryAndUncertifiedEntries) {
  TestRobotBridge bridge(robot());
  JumpController none(robot(), defaultConfig(), nullptr);
  ASSERT_TRUE(standUp(bridge, none));
  std::string why;
  EXPECT_FALSE(none.requestJump(frontJump(0.2), 1, &why));
  EXPECT_NE(why.find("no trajectory library"), std::string::npos) << why;

  ControllerConfig strict = defaultConfig();
  strict.allow_uncertified = false;
  TestRobotBridge bridge2(robot());
  JumpController ctrl(robot(), strict, &syntheticLibrary());
  ASSERT_TRUE(standUp(bridge2, ctrl));
  EXPECT_FALSE(ctrl.requestJump(frontJump(0.2), 1, &why));
  EXPECT_NE(why.find("no library entry fits"), std::string::npos) << why;
}

// A library built in memory skips the load's plausibility check: the controller checks the selected entry
// against its model before accepting it (a CRC-valid but hostile trajectory is never played).
TEST(JumpCommandsState, ImplausibleSelectedEntryIsRefused) {
  std::vector<LibraryEntry> entries = syntheticLibrary().entries();
  std::vector<Trajectory> trajectories;
  for (const LibraryEntry& e : entries) {
    SyntheticHopOptions o;
    o.forward_distance = e.task.distance;
    trajectories.push_back(makeSyntheticHop(robot(), o));
  }
  ASSERT_FALSE(trajectories.empty());
  for (Trajectory& t : trajectories) t.frames[3].tau_ff[2] = -1.6e211;
  const TrajectoryLibrary hostile = TrajectoryLibrary::fromEntries(entries, trajectories);
  TestRobotBridge bridge(robot());
  JumpController ctrl(robot(), defaultConfig(), &hostile);
  ASSERT_TRUE(standUp(bridge, ctrl));
  std::string why;
  EXPECT_FALSE(ctrl.requestJump(frontJump(0.2), 1, &why));
  EXPECT_NE(why.find("implausible for this robot"), std::string::npos) << why;
  EXPECT_NE(why.find("'tau_ff_FR_knee'"), std::string::npos) << why;
  runFor(bridge, ctrl, 0.05);
  EXPECT_EQ(ctrl.status().state, FsmStateName::kBalanceStand);
  // The synthetic hops themselves are plausible: the same library unmodified is accepted.
  TestRobotBridge bridge2(robot());
  JumpController ok(robot(), defaultConfig(), &syntheticLibrary());
  ASSERT_TRUE(standUp(bridge2, ok));
  EXPECT_TRUE(ok.requestJump(frontJump(0.2), 1, &why)) << why;
}

}  // namespace
}  // namespace jump::fsm
