// Online planning in jump_ctrl: the lock-free handoff between the planner's worker and the loop (slots, the
// loop side free of allocation), and the controller process playing a plan made on the worker over memq://
// (a fake plan function stands in for the planner; tests/sim/online_plan.sh runs the real one).
#include <gtest/gtest.h>

#include <lcm/lcm-cpp.hpp>

#include <sched.h>

#include <atomic>
#include <chrono>
#include <thread>

#include "allocation_counter.h"
#include "jump_ctrl/controller_process.h"
#include "jump_ctrl/plan_handoff.h"
#include "process_test_support.h"
#include "jump_fsm/synthetic_jump.h"
#include "jump_fsm/test_bridge.h"

namespace jump::fsm {
namespace {
using ::jump::testing::AllocationCounter;

struct Counted {
  explicit Counted(std::atomic<int>* live) : live(live) { ++*live; }
  ~Counted() { --*live; }
  std::atomic<int>* live;
};

TEST(PlanHandoff, SlotHandsOverOneObjectAndReturnsTheUntakenOne) {
  std::atomic<int> live{0};
  {
    HandoffSlot<Counted> slot;
    EXPECT_EQ(slot.take(), nullptr);
    auto* a = new Counted(&live);
    EXPECT_EQ(slot.publish(a), nullptr);
    auto* b = new Counted(&live);
    EXPECT_EQ(slot.publish(b), a) << "the untaken object comes back to the worker";
    delete a;
    Counted* got = slot.take();
    EXPECT_EQ(got, b);
    EXPECT_EQ(slot.take(), nullptr);
    delete got;
    slot.publish(new Counted(&live));  // left in the slot: freed with it
  }
  EXPECT_EQ(live.load(), 0);
}

TEST(PlanHandoff, RetireSlotsRefuseWhenFullAndDrainFreesAll) {
  std::atomic<int> live{0};
  RetireSlots<Counted, 2> slots;
  auto* a = new Counted(&live);
  auto* b = new Counted(&live);
  auto* c = new Counted(&live);
  EXPECT_TRUE(slots.retire(nullptr));
  EXPECT_TRUE(slots.retire(a));
  EXPECT_TRUE(slots.retire(b));
  EXPECT_FALSE(slots.retire(c)) << "full: the caller keeps it";
  EXPECT_EQ(slots.drain(), 2u);
  EXPECT_EQ(live.load(), 1);
  EXPECT_TRUE(slots.retire(c));
  EXPECT_EQ(slots.drain(), 1u);
  EXPECT_EQ(live.load(), 0);
}

// A plan function that allocates its result, then holds until released (the test counts the loop side while
// the worker does nothing).
struct GatedPlan {
  std::atomic<bool> release{false};
  std::atomic<bool> holding{false};
  Trajectory trajectory;
  bool pass = true;
  OnlinePlanFunction function() {
    return [this](const OnlineRequest&, OnlineProgress* progress) {
      auto r = std::make_unique<OnlineResult>();
      r->trajectory = trajectory;
      r->passed = pass;
      r->message = pass ? "fake plan" : "fake plan failed";
      progress->evaluations.store(1234);
      holding.store(true);
      while (!release.load() && !progress->cancel.load()) std::this_thread::sleep_for(std::chrono::milliseconds(1));
      return r;
    };
  }
};

template <class Pred>
bool waitUntil(Pred pred, double seconds = 10) {
  const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
  while (!pred()) {
    if (std::chrono::steady_clock::now() > end) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  return true;
}

TEST(OnlinePlanner, LoopSideAllocatesNothing) {
  GatedPlan gate;
  OnlinePlanner planner(gate.function());
  OnlineRequest req;
  req.sequence = 7;
  AllocationCounter::start();
  const bool requested = planner.request(req);
  const long request_allocations = AllocationCounter::stop();
  ASSERT_TRUE(requested);
  ASSERT_TRUE(waitUntil([&] { return gate.holding.load(); }));
  AllocationCounter::start();
  const bool busy = planner.busy();
  const bool second = planner.request(req);
  OnlineResult* early = planner.take();
  const long evaluations = planner.progress().evaluations.load();
  const long waiting_allocations = AllocationCounter::stop();
  EXPECT_EQ(request_allocations, 0);
  EXPECT_EQ(waiting_allocations, 0);
  EXPECT_TRUE(busy);
  EXPECT_FALSE(second) << "one plan at a time";
  EXPECT_EQ(early, nullptr);
  EXPECT_EQ(evaluations, 1234);
  gate.release.store(true);
  ASSERT_TRUE(waitUntil([&] { return !planner.busy(); }));
  AllocationCounter::start();
  OnlineResult* r = planner.take();
  planner.retire(r);
  const long take_allocations = AllocationCounter::stop();
  EXPECT_EQ(take_allocations, 0);
  ASSERT_NE(r, nullptr);  // retired, not freed here: the worker frees it
}

TEST(OnlinePlanner, AThrowingPlanBecomesAFailedResult) {
  OnlinePlanner planner([](const OnlineRequest&, OnlineProgress*) -> std::unique_ptr<OnlineResult> {
    throw std::runtime_error("no planner config");
  });
  OnlineRequest req;
  req.sequence = 3;
  ASSERT_TRUE(planner.request(req));
  ASSERT_TRUE(waitUntil([&] { return !planner.busy(); }));
  OnlineResult* r = planner.take();
  ASSERT_NE(r, nullptr);
  EXPECT_FALSE(r->passed);
  EXPECT_EQ(r->request.sequence, 3u);
  EXPECT_NE(r->message.find("no planner config"), std::string::npos) << r->message;
  planner.retire(r);
}

TEST(OnlinePlanner, TheWorkerYieldsAsAskedAndNeverBecomesRealTime) {
  // kIdle for a loop at default scheduling; kBackground beside a SCHED_FIFO loop, which preempts it on waking,
  // so that the worker still plans on a busy computer (a SCHED_IDLE worker there starves).
  const auto none = [](const OnlineRequest&, OnlineProgress*) { return std::unique_ptr<OnlineResult>(); };
  OnlinePlanner idle(none), background(none, WorkerPriority::kBackground);
  ASSERT_TRUE(waitUntil([&] { return idle.workerPolicy() >= 0 && background.workerPolicy() >= 0; }));
  EXPECT_EQ(idle.workerPolicy(), SCHED_IDLE);
  EXPECT_EQ(idle.workerNice(), 19);
  EXPECT_EQ(background.workerPolicy(), SCHED_OTHER);
  EXPECT_EQ(background.workerNice(), 10);
}

// ---- The controller process with an online planner (memq://, the test back end, the synthetic hops) ----

using testing::frontJump;
using testing::robot;

class OnlineProcess : public ::testing::Test {
 protected:
  OnlineProcess()
      : lcm("memq://"),
        library(makeSyntheticLibrary(robot())),
        bridge(robot()),
        ctrl(robot(), testing::uncertifiedControllerConfig(), &library),
        config(testing::unpacedProcessConfig()),
        process(lcm, bridge, ctrl, config, CommandPolicy::insecure()) {
    // The "plan" of a 0.25 m jump the synthetic library misses (0.1, 0.2, 0.3 m): its 0.3 m hop.
    gate.trajectory = *library.select(frontJump(0.3), SelectorOptions{}).trajectory;
    gate.release.store(true);
  }
  void steps(int n) {
    for (int i = 0; i < n; ++i) process.step();
  }
  void standAndArm() {
    fsm_command_lcmt m{};
    m.sequence = 1;
    m.control_mode = 1;  // stand_up
    lcm.publish(config.channels.fsm_command, &m);
    steps(1700);
    ASSERT_EQ(ctrl.status().state, FsmStateName::kBalanceStand);
    m.sequence = 2;
    m.control_mode = kArmCommand;
    m.arm_duration = 20;
    lcm.publish(config.channels.fsm_command, &m);
    steps(1);
    ASSERT_TRUE(process.arming().armed());
  }
  void sendOnlineJump(double distance, int seq) {
    jump_command_lcmt m = commandFromTask(frontJump(distance), seq, 0);
    m.online = 1;
    lcm.publish(config.channels.jump_command, &m);
  }
  // Steps until the worker's result has been taken (bounded).
  void stepUntilPlanned() {
    for (int i = 0; i < 20000 && process.processStatus().online_state == 1; ++i) {
      process.step();
      std::this_thread::sleep_for(std::chrono::microseconds(50));
    }
  }
  lcm::LCM lcm;
  TrajectoryLibrary library;
  TestRobotBridge bridge;
  JumpController ctrl;
  ProcessConfig config;
  GatedPlan gate;
  std::unique_ptr<OnlinePlanner> planner;  // outlives the process, which hands its results back
  ControllerProcess process;
  void startPlanner() {
    planner = std::make_unique<OnlinePlanner>(gate.function());
    process.setOnlinePlanner(planner.get());
  }
};

TEST_F(OnlineProcess, RefusedWhenOnlinePlanningIsOff) {
  standAndArm();
  sendOnlineJump(0.25, 1);
  steps(1);
  EXPECT_NE(ctrl.status().last_refusal.find("online planning is off"), std::string::npos) << ctrl.status().last_refusal;
  EXPECT_FALSE(process.processStatus().online_planning);
}

TEST_F(OnlineProcess, APlanMadeOnTheWorkerIsPlayedAndLands) {
  startPlanner();
  standAndArm();
  sendOnlineJump(0.25, 1);
  steps(1);
  EXPECT_EQ(process.processStatus().online_state, static_cast<int32_t>(OnlineState::kPlanning));
  EXPECT_EQ(process.processStatus().online_sequence, 1);
  stepUntilPlanned();
  const ProcessStatus& p = process.processStatus();
  EXPECT_EQ(p.online_state, static_cast<int32_t>(OnlineState::kReady)) << p.online_message;
  EXPECT_EQ(ctrl.status().accepted_sequence, 1u);
  EXPECT_EQ(ctrl.status().selected_entry, "");  // the fake result's entry has no id
  steps(2000);
  EXPECT_EQ(ctrl.status().jumps_completed, 1u) << ctrl.status().fault << ctrl.status().last_refusal;
}

TEST_F(OnlineProcess, AFailedPlanIsReportedAndNotPlayed) {
  gate.pass = false;
  startPlanner();
  standAndArm();
  sendOnlineJump(0.25, 1);
  steps(1);
  stepUntilPlanned();
  EXPECT_EQ(process.processStatus().online_state, static_cast<int32_t>(OnlineState::kFailed));
  EXPECT_STREQ(process.processStatus().online_message, "fake plan failed");
  steps(500);
  EXPECT_EQ(ctrl.status().state, FsmStateName::kBalanceStand);
  EXPECT_EQ(ctrl.status().requests_accepted, 0u);
}

TEST_F(OnlineProcess, AnEntryWithinTheAccuracyIsPlayedWithoutPlanning) {
  startPlanner();
  standAndArm();
  sendOnlineJump(0.2, 1);
  steps(1);
  EXPECT_EQ(process.processStatus().online_state, static_cast<int32_t>(OnlineState::kIdle));
  EXPECT_EQ(ctrl.status().accepted_sequence, 1u) << ctrl.status().last_refusal;
}

}  // namespace
}  // namespace jump::fsm
