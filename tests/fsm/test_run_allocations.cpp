// runOnce() (the control tick: estimator, FSM, every state's run(), safety checks, leg controller) must not
// allocate. Global operator new is replaced by a counting one; a whole session (stand up, balance, jump,
// flight, landing, settle, e-stop, damping) runs with counting on and must count zero.
#include <gtest/gtest.h>

#include <vector>

#include "allocation_counter.h"
#include "fsm_test_support.h"

namespace jump::fsm {
namespace {
using namespace jump::fsm::testing;
using jump::testing::AllocationCounter;

// Ticks the controller only (the bridge's own work is not the controller's), counting allocations.
long countedTicks(TestRobotBridge& bridge, JumpController& ctrl, double seconds) {
  RobotSensors sensors;
  JointCommands commands;
  long allocations = 0;
  const long n = static_cast<long>(seconds / ctrl.dt());
  for (long i = 0; i < n; ++i) {
    const bool ok = bridge.read(&sensors);
    AllocationCounter::start();
    ctrl.runOnce(sensors, &commands, ok);
    allocations += AllocationCounter::stop();
    bridge.write(commands);
    bridge.advance(ctrl.dt());
  }
  return allocations;
}

TEST(RunAllocations, CounterSeesAllocations) {
  AllocationCounter::start();
  auto* p = new std::vector<int>(100);
  const long seen = AllocationCounter::stop();
  delete p;
  EXPECT_GE(seen, 1) << "the counting operator new must be the one in use";
}

TEST(RunAllocations, WholeSessionAllocatesNothingInRunOnce) {
  TestRobotBridge bridge(robot());
  JumpController ctrl(robot(), defaultConfig(), &syntheticLibrary());
  std::string why;
  EXPECT_EQ(countedTicks(bridge, ctrl, 0.2), 0) << "passive";
  ASSERT_TRUE(ctrl.requestControlMode(ControlMode::kStandUp, &why)) << why;
  EXPECT_EQ(countedTicks(bridge, ctrl, 1.8), 0) << "stand up + balance stand";
  ASSERT_EQ(ctrl.status().state, FsmStateName::kBalanceStand);
  ASSERT_TRUE(ctrl.requestJump(frontJump(0.2), 1, &why)) << why;
  EXPECT_EQ(countedTicks(bridge, ctrl, 2.0), 0) << "jump: blend, stance, flight, untuck, landing, settle";
  const JumpStatus s = ctrl.status();
  EXPECT_EQ(s.jumps_completed, 1u) << s.fault;
  // Refused jump start inside the loop (not standing) writes its reason without allocating.
  ASSERT_TRUE(ctrl.requestJump(frontJump(0.2), 2, &why)) << why;
  bridge.forceOrientation(true, Quat(Eigen::AngleAxisd(1.0, Vec3::UnitX())));
  EXPECT_EQ(countedTicks(bridge, ctrl, 0.05), 0) << "fault -> damping";
  EXPECT_EQ(ctrl.status().state, FsmStateName::kDamping);
  bridge.setReadFails(true);
  EXPECT_EQ(countedTicks(bridge, ctrl, 0.05), 0) << "failed reads in damping";
}

}  // namespace
}  // namespace jump::fsm
