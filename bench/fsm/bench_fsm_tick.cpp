// One control tick (JumpController::runOnce: state estimate, FSM with its safety checks, the jump state's
// run(), leg controller clamps) at fixed points of a jump on the test back end. Aim: < 5 us.
//   build/bin/bench_fsm_tick --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>

#include "jump_fsm/jump_controller.h"
#include "jump_fsm/synthetic_jump.h"
#include "jump_fsm/test_bridge.h"

namespace {
using namespace jump;
using namespace jump::fsm;

const RobotModel& robot() {
  static const RobotModel m = loadRobotModel(defaultRobotConfigPath());
  return m;
}
const TrajectoryLibrary& library() {
  static const TrajectoryLibrary lib = makeSyntheticLibrary(robot());
  return lib;
}

// Runs the robot until the jump reaches `stage`, then repeats the tick with the sensors of that moment (the
// clock does not advance, so every iteration does the same stage's work).
void tickIn(benchmark::State& state, JumpStage stage) {
  TestRobotBridge bridge(robot());
  ControllerConfig cfg = loadControllerConfig(defaultControllerConfigPath());
  cfg.allow_uncertified = true;  // the synthetic hops are never certified
  JumpController ctrl(robot(), cfg, &library());
  std::string why;
  ctrl.requestControlMode(ControlMode::kStandUp, &why);
  runControlLoop(bridge, ctrl, ctrl.dt(), 1700);
  JumpTask task = defaultTask(JumpFamily::kFrontJump);
  task.distance = 0.2;
  if (!ctrl.requestJump(task, 1, &why)) {
    state.SkipWithError(why.c_str());
    return;
  }
  for (int i = 0; i < 3000 && ctrl.status().stage != stage; ++i) runControlLoop(bridge, ctrl, ctrl.dt(), 1);
  if (ctrl.status().stage != stage) {
    state.SkipWithError("stage not reached");
    return;
  }
  RobotSensors sensors;
  bridge.read(&sensors);
  JointCommands commands;
  for (auto _ : state) {
    ctrl.runOnce(sensors, &commands);
    benchmark::DoNotOptimize(commands);
  }
  if (ctrl.status().stage != stage) state.SkipWithError("left the stage while measuring");
}

void BM_JumpTickStance(benchmark::State& s) { tickIn(s, JumpStage::kStance); }
void BM_JumpTickFlight(benchmark::State& s) { tickIn(s, JumpStage::kFlight); }
void BM_JumpTickUntuck(benchmark::State& s) { tickIn(s, JumpStage::kUntuck); }
void BM_JumpTickLanding(benchmark::State& s) { tickIn(s, JumpStage::kLanding); }
BENCHMARK(BM_JumpTickStance);
BENCHMARK(BM_JumpTickFlight);
BENCHMARK(BM_JumpTickUntuck);
BENCHMARK(BM_JumpTickLanding);

}  // namespace
