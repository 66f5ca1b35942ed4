// Real-time factor (simulated seconds per wall second) of the MuJoCo Mini Cheetah: physics alone, and a
// whole closed-loop hop (stand, jump, land, stand; ~3 s simulated) with the controller in the loop.
// Run: build/bin/bench_sim --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>

#include <filesystem>

#include "jump_sim/certification.h"
#include "jump_sim/hop_trajectory.h"
#include "jump_sim/jump_run.h"
#include "jump_sim/mujoco_plant.h"
#include "jump_sim/playback_controller.h"
#include "jump/showcase_tasks.h"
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

// A fixture library of three planned jumps of tests/sim/data (back flip, 30 cm window, 0.4 m front jump) in a
// temporary directory.
std::string fixtureLibrary() {
  namespace fs = std::filesystem;
  const std::string dir = (fs::temp_directory_path() / "bench_sim_fixture_library").string();
  fs::remove_all(dir);
  fs::create_directories(dir);
  struct Fixture {
    const char *id, *preset, *family, *distance;
  };
  const Fixture fixtures[] = {{"back_flip", "back_flip", "", ""},
                              {"window_30cm", "window_30cm", "", ""},
                              {"front_jump_0p4", "", "front_jump", "0.4"}};
  jump::LibraryIndex index;
  index.robot = robot().name;
  for (const Fixture& f : fixtures) {
    jump::LibraryEntry e;
    e.id = f.id;
    e.file = std::string(f.id) + ".traj";
    e.feasible = true;
    if (*f.preset) {
      const auto task = jump::showcaseTask(f.preset);
      if (!task) return "";
      e.task = *task;
    } else {
      e.task = jump::defaultTask(*jump::familyFromName(f.family));
      e.task.distance = std::stod(f.distance);
    }
    e.pos_d = e.task.targetPosition(robot());
    fs::copy_file(std::string(JUMP_SIM_TEST_DATA) + "/" + e.file, dir + "/" + e.file);
    index.entries.push_back(e);
  }
  jump::writeLibraryIndex(dir + "/index.yaml", index);
  return dir;
}

// One randomized certification of the fixture library with the project's controller: every entry's nominal
// run and state.range(0) rollouts, 2 jobs (docs/simulation.md extrapolates it to the small library).
void BM_RandomizedCertification(benchmark::State& state) {
  const std::string dir = fixtureLibrary();
  if (dir.empty()) return state.SkipWithError("fixture task invalid");
  jump::sim::CertifyOptions opt;
  opt.jobs = 2;
  opt.robust = static_cast<int>(state.range(0));
  opt.write_index = false;
  const jump::sim::ControllerFactory fsm = [](const jump::JumpTask& task, const jump::Trajectory& traj) {
    return jump::sim::makeFsmControllerForTrajectory(robot(), "", task, traj);
  };
  int runs = 0;
  for (auto _ : state) {
    const jump::sim::CertifySummary s = jump::sim::certifyLibrary(dir, robot(), simConfig(), fsm, opt);
    runs = s.ran * (1 + opt.robust);
  }
  state.counters["runs"] = runs;
  state.counters["runs_per_s"] = benchmark::Counter(runs, benchmark::Counter::kIsIterationInvariantRate);
}
BENCHMARK(BM_RandomizedCertification)->Arg(2)->Unit(benchmark::kSecond)->UseRealTime()->Iterations(1);
#endif

}  // namespace
