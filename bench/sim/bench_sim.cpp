// Real-time factor (simulated seconds per wall second) of the MuJoCo Mini Cheetah: physics alone, and a
// whole closed-loop hop (stand, jump, land, stand; ~3 s simulated) with the controller in the loop.
// Run: build/bin/bench_sim --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>

#include "jump_sim/hop_trajectory.h"
#include "jump_sim/jump_run.h"
#include "jump_sim/mujoco_plant.h"
#include "jump_sim/playback_controller.h"
#ifdef JUMP_SIM_HAVE_FSM
#include "jump_sim/fsm_loop_controller.h"
#endif

namespace {

const jump::RobotModel& robot() {
  static const jump::RobotModel r = jump::loadRobotModel(jump::defaultRobotConfigPath());
  return r;
}
const jump::sim::SimConfig& simConfig() {
  static const jump::sim::SimConfig c = jump::sim::loadSimConfig(jump::sim::defaultSimConfigPath());
  return c;
}

// One 0.5 ms physics step with the motor-driver PD law while standing.
void BM_PlantStepStanding(benchmark::State& state) {
  jump::sim::MujocoPlant plant(robot(), simConfig());
  jump::JointCommands cmd;
  cmd.q_des = robot().standJointVector();
  cmd.kp.fill(100);
  cmd.kd.fill(2);
  long steps = 0;
  for (auto _ : state) {
    plant.stepPd(cmd);
    ++steps;
  }
  state.counters["realtime_factor"] =
      benchmark::Counter(static_cast<double>(steps) * plant.timestep(), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_PlantStepStanding);

template <typename MakeController>
void runHop(benchmark::State& state, MakeController make) {
  const jump::sim::HopSpec spec;
  const jump::Trajectory traj = jump::sim::makeHopTrajectory(robot(), spec);
  const jump::JumpTask task = jump::sim::hopTask(spec);
  jump::sim::MujocoPlant plant(robot(), simConfig(), &task);
  double simulated = 0;
  bool all_ok = true;
  for (auto _ : state) {
    auto controller = make(task, traj);
    const jump::sim::JumpMetrics m = jump::sim::runClosedLoop(plant, *controller, task, jump::sim::RunOptions{});
    simulated += m.sim_time;
    all_ok = all_ok && m.success;
  }
  state.counters["realtime_factor"] = benchmark::Counter(simulated, benchmark::Counter::kIsRate);
  if (!all_ok) state.SkipWithError("the hop did not land");
}

void BM_ClosedLoopHopPlayback(benchmark::State& state) {
  runHop(state, [](const jump::JumpTask&, const jump::Trajectory& traj) {
    return jump::sim::makePlaybackController(robot(), jump::sim::PlaybackConfig{}, &traj);
  });
}
BENCHMARK(BM_ClosedLoopHopPlayback)->Unit(benchmark::kMillisecond)->UseRealTime();

#ifdef JUMP_SIM_HAVE_FSM
void BM_ClosedLoopHopFsm(benchmark::State& state) {
  runHop(state, [](const jump::JumpTask& task, const jump::Trajectory& traj) {
    return jump::sim::makeFsmControllerForTrajectory(robot(), "", task, traj);
  });
}
BENCHMARK(BM_ClosedLoopHopFsm)->Unit(benchmark::kMillisecond)->UseRealTime();
#endif

}  // namespace
