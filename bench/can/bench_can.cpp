// Per-tick round trip of the 12 motors over SocketCAN, set against the 1 Mbit/s bus budget
// (docs/can-wiring.md "Measured"). BM_TickRoundTrip needs vcan0..vcan4 with MotorEmulator motors in a thread of
// this process: run it in the guest through `scripts/can/run_hil.sh --suite bench` (TCG-emulated: the figure
// is a property of the emulated machine, not of the robot's computer). The codec benchmarks run anywhere.
#include <benchmark/benchmark.h>

#include <atomic>
#include <memory>
#include <thread>

#include "jump/robot_model.h"
#include "jump/config_dir.h"
#include "jump_can/bus_budget.h"
#include "jump_can/bus_manager.h"
#include "jump_can/can_config.h"
#include "jump_can/joint_mapping.h"
#include "jump_can/motor_emulator.h"

using namespace jump;
using namespace jump::can;

namespace {

const MotorRanges kRanges{{-12.5, 12.5}, {-65, 65}, {0, 500}, {0, 5}, {-18, 18}};

void BM_EncodeCommand(benchmark::State& state) {
  MotorCommand c{1.0, -2.0, 40.0, 1.0, 3.0};
  for (auto _ : state) {
    c.p_des += 1e-9;
    benchmark::DoNotOptimize(encodeCommand(c, kRanges));
  }
}
BENCHMARK(BM_EncodeCommand);

void BM_DecodeReply(benchmark::State& state) {
  const uint8_t d[6] = {2, 0x81, 0x23, 0x7F, 0x08, 0x12};
  MotorReply r;
  for (auto _ : state) {
    benchmark::DoNotOptimize(decodeReply(d, 6, kRanges, &r));
    benchmark::DoNotOptimize(r);
  }
}
BENCHMARK(BM_DecodeReply);

// 12 commands out, 12 replies in, through the kernel's vcan, against emulated firmware in another thread.
void BM_TickRoundTrip(benchmark::State& state) {
  const RobotModel model = loadRobotModel(defaultRobotConfigPath());
  CanConfig config = loadCanConfig(::jump::configDir() + "/robot_interface/can_vcan.yaml");
  RigidJointPlant plant(model.standJointVector());
  EmulatorOptions options;
  std::unique_ptr<MotorEmulator> emulator_ptr;
  try {
    emulator_ptr = std::make_unique<MotorEmulator>(config, &plant, options);
  } catch (const CanError& e) {
    state.SkipWithError(e.what());  // no vcan here: run it through scripts/can/run_hil.sh --suite bench
    for (auto _ : state) {
    }
    return;
  }
  MotorEmulator& emulator = *emulator_ptr;
  std::atomic<bool> stop{false};
  std::thread serve([&] { emulator.run(stop, 600.0); });
  {
    BusManager bus(config, model);
    if (!bus.sendSpecialToAll(SpecialFrame::kEnterMotorMode).empty()) {
      state.SkipWithError("motors did not answer enter-motor-mode");
    }
    std::array<MotorCommand, kNumJoints> commands;
    for (int m = 0; m < kNumJoints; ++m) {
      commands[m] = toMotor(config.motors[m].map, JointCommand{model.standJointVector()[m], 0, 30, 1, 0});
    }
    int64_t incomplete = 0;
    for (auto _ : state) {
      const TickReport r = bus.exchange(commands);
      incomplete += r.replies != kNumJoints;
    }
    bus.sendSpecialToAll(SpecialFrame::kExitMotorMode);
    const BusBudget budget = busBudget(config.bitrate, config.timing.control_period_s);
    state.counters["incomplete_ticks"] = static_cast<double>(incomplete);
    state.counters["wire_us_per_bus_nominal"] = budget.wire_time_nominal_s * 1e6;
    state.counters["wire_us_per_bus_worst"] = budget.wire_time_worst_s * 1e6;
    state.counters["bus_load_worst"] = budget.load_worst;
  }
  stop = true;
  serve.join();
}
BENCHMARK(BM_TickRoundTrip)->Unit(benchmark::kMicrosecond)->UseRealTime()->MinTime(1.0);

}  // namespace
