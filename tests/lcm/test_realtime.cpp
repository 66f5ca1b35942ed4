// jump_ctrl's real-time setup (jump_ctrl/realtime.h): the loop's lateness histogram, the option checks and
// the process config's scheduling block.
#include <gtest/gtest.h>

#include <pthread.h>
#include <sched.h>
#include <unistd.h>

#include <array>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iterator>
#include <string>
#include <thread>
#include <vector>

#include "../support/config_edit.h"
#include "jump_ctrl/process_config.h"
#include "jump_ctrl/realtime.h"

namespace jump::fsm {
namespace {

TEST(LatenessHistogram, QuantilesToTheMicrosecondBelowOneMillisecond) {
  LatenessHistogram h;
  EXPECT_EQ(h.quantile(0.5), 0.0) << "empty";
  for (int i = 0; i < 100; ++i) h.add((i + 0.5) * 1e-6);  // 0.5, 1.5, ..., 99.5 us
  EXPECT_EQ(h.count(), 100);
  EXPECT_NEAR(h.quantile(0.5), 50e-6, 1e-9);   // the 50th value lies in [49, 50) us: upper edge 50 us
  EXPECT_NEAR(h.quantile(0.99), 99e-6, 1e-9);
  EXPECT_NEAR(h.quantile(1.0), 99.5e-6, 1e-12) << "never above the exact maximum";
  EXPECT_NEAR(h.max(), 99.5e-6, 1e-12);
  h.add(-1e-3);  // early: on time
  h.add(std::nan(""));
  EXPECT_EQ(h.count(), 102);
  EXPECT_EQ(h.quantile(0.0), 1e-6);
}

TEST(LatenessHistogram, CoarseBinsAboveOneMillisecondAndAnOverflow) {
  LatenessHistogram h;
  for (int i = 0; i < 98; ++i) h.add(10e-6);
  h.add(5.05e-3);  // 100 us bins: [5.0, 5.1) ms
  h.add(0.5);      // beyond 100 ms: the overflow bin, reported by the exact maximum
  EXPECT_NEAR(h.quantile(0.5), 11e-6, 1e-9);
  EXPECT_NEAR(h.quantile(0.99), 5.1e-3, 1e-9);
  EXPECT_EQ(h.quantile(1.0), 0.5);
  h.clear();
  EXPECT_EQ(h.count(), 0);
  EXPECT_EQ(h.max(), 0.0);
}

TEST(Realtime, OptionsAreCheckedAndTheDefaultChangesNothing) {
  EXPECT_EQ(checkRealtimeOptions({}), "");
  EXPECT_EQ(applyRealtime({}), "default scheduling");
  RealtimeOptions o;
  o.fifo_priority = 100;
  EXPECT_NE(checkRealtimeOptions(o).find("SCHED_FIFO priority 100 outside"), std::string::npos);
  EXPECT_THROW(applyRealtime(o), std::runtime_error);
  o = {};
  o.cpu = -2;
  EXPECT_NE(checkRealtimeOptions(o).find("cpu -2 outside"), std::string::npos);
  // A CPU this machine does not have: the call fails, with its name, and is not ignored.
  o.cpu = CPU_SETSIZE - 1;
  try {
    applyRealtime(o);
    ADD_FAILURE() << "affinity to CPU " << o.cpu << " accepted";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("sched_setaffinity"), std::string::npos) << e.what();
  }
}

// The online planner's worker is kept off the loop's CPU: every other CPU it had, never an empty set.
TEST(Realtime, AThreadIsKeptOffTheLoopsCpu) {
  cpu_set_t allowed;
  ASSERT_EQ(sched_getaffinity(0, sizeof allowed, &allowed), 0);
  int loop_cpu = 0;
  while (!CPU_ISSET(loop_cpu, &allowed)) ++loop_cpu;
  std::atomic<bool> done{false};
  std::thread worker([&] { while (!done.load()) std::this_thread::sleep_for(std::chrono::milliseconds(1)); });
  const std::string said = keepThreadOffCpu(worker.native_handle(), loop_cpu);
  cpu_set_t now;
  ASSERT_EQ(pthread_getaffinity_np(worker.native_handle(), sizeof now, &now), 0);
  cpu_set_t expected = allowed;
  if (CPU_COUNT(&allowed) > 1) {
    CPU_CLR(loop_cpu, &expected);
    EXPECT_NE(said.find("off cpu " + std::to_string(loop_cpu)), std::string::npos) << said;
    EXPECT_NE(keepThreadOffCpu(worker.native_handle(), loop_cpu).find("already"), std::string::npos);
  } else {
    EXPECT_NE(said.find("its only CPU"), std::string::npos) << said;
  }
  EXPECT_TRUE(CPU_EQUAL(&now, &expected)) << said;
  EXPECT_THROW(keepThreadOffCpu(worker.native_handle(), -1), std::runtime_error);
  done.store(true);
  worker.join();
}

TEST(Realtime, ProcessConfigSchedulingBlock) {
  const ProcessConfig shipped = loadProcessConfig(defaultProcessConfigPath());
  EXPECT_EQ(shipped.scheduling.fifo_priority, 0) << "off unless asked for";
  EXPECT_EQ(shipped.scheduling.cpu, -1);
  EXPECT_FALSE(shipped.scheduling.lock_memory);
  std::ifstream in(defaultProcessConfigPath());
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const std::string path = ::testing::TempDir() + "jump_ctrl_scheduling_" + std::to_string(::getpid()) + ".yaml";
  auto load = [&](const std::string& block) {
    const size_t at = text.find("scheduling:"), end = text.find("command_auth:");
    std::ofstream(path) << text.substr(0, at) + block + text.substr(end);
    try {
      const ProcessConfig c = loadProcessConfig(path);
      std::remove(path.c_str());
      return std::to_string(c.scheduling.fifo_priority) + " " + std::to_string(c.scheduling.cpu) + " " +
             (c.scheduling.lock_memory ? "lock" : "nolock");
    } catch (const std::exception& e) {
      std::remove(path.c_str());
      return std::string(e.what());
    }
  };
  EXPECT_EQ(load("scheduling:\n  fifo_priority: 80\n  cpu: 1\n  mlockall: true\n"), "80 1 lock");
  EXPECT_NE(load("scheduling:\n  fifo_priority: 100\n  cpu: -1\n  mlockall: false\n").find("fifo_priority"), std::string::npos);
  EXPECT_NE(load("scheduling:\n  fifo_priority: 2.5\n  cpu: -1\n  mlockall: false\n").find("scheduling.fifo_priority is not an integer"),
            std::string::npos);
  EXPECT_NE(load("scheduling:\n  fifo_priority: 0\n  cpu: -2\n  mlockall: false\n").find("cpu"), std::string::npos);
  EXPECT_NE(load("scheduling:\n  fifo_priority: 0\n  cpu: -1\n  mlockall: maybe\n").find("mlockall must be true or false"),
            std::string::npos);
  EXPECT_NE(load("scheduling:\n  fifo_priority: 0\n  cpu: -1\n  mlockall: false\n  nice: 3\n").find("unknown key scheduling.nice"),
            std::string::npos);
  EXPECT_NE(load("").find("missing section 'scheduling'"), std::string::npos);
}

TEST(ProcessConfig, AMisspeltKeyIsRefusedByItsPath) {
  test::expectRefusals(defaultProcessConfigPath(), loadProcessConfig, {
      {"lcm_url:", "lcm_uri:", "unknown key lcm_uri"},
      {"  jump_status: 20", "  jump_status: 20\n  jump_stauts: 20", "unknown key publish_rates_hz.jump_stauts"},
      {"  leg_control_data: leg_control_data", "  leg_contrl_data: leg_control_data",
       "unknown key channels.leg_contrl_data"}});
}

TEST(ProcessConfig, ANonNumberIsRefusedNeverZero) {
  test::expectRefusals(defaultProcessConfigPath(), loadProcessConfig, {
      {"  jump_status: 20", "  jump_status: twenty", "publish_rates_hz.jump_status is not a number"},
      {"max_messages_per_tick: 4 ", "max_messages_per_tick: 4x ", "max_messages_per_tick is not an integer"},
      {"timestamp_window: 0.5", "timestamp_window: \"\"", "command_auth.timestamp_window is not a number"},
      {"overrun_warning_interval: 1.0", "overrun_warning_interval: [1.0]", "overrun_warning_interval is not a number"}});
}

// online_planning and online_planning_budget are optional; without online_planning the back end decides.
TEST(ProcessConfig, OnlinePlanningKeys) {
  const ProcessConfig shipped = loadProcessConfig(defaultProcessConfigPath());
  EXPECT_FALSE(shipped.online_planning.enabled.has_value());
  EXPECT_EQ(shipped.online_planning.budget, 0);
  std::ifstream in(defaultProcessConfigPath());
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const std::string path = ::testing::TempDir() + "jump_ctrl_online.yaml";
  std::ofstream(path) << text << "online_planning: true\n";
  EXPECT_EQ(loadProcessConfig(path).online_planning.enabled, std::optional<bool>(true));
  std::remove(path.c_str());
  test::expectRefusals(defaultProcessConfigPath(), loadProcessConfig, {
      {"# online_planning: true", "online_planning: maybe", "online_planning must be true or false"},
      {"# online_planning: true", "online_plannning: true", "unknown key online_plannning"},
      {"online_planning_budget: 0", "online_planning_budget: -1", "online_planning_budget"}});
}

}  // namespace
}  // namespace jump::fsm
