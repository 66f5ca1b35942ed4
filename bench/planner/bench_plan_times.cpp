// Time to a plan per family on 2 threads (median time to the first feasible design and to the final result):
// planJump at the default budget and solver for seeds 1-3, wall time.
// Counters (medians over the seeds): first_feasible_s (optimiser's coarse grid, as --json reports it),
// final_s (the whole planJump call: optimisation, final 1 ms check, trajectory, re-simulation),
// final_cpu_s (CPU seconds of the process, both threads, for the same call: wall = CPU / 2 on an idle machine),
// evals_to_first_feasible, and feasible = seeds feasible on the final check. One iteration per family
// (~10-30 s each on an idle machine); filter with --benchmark_filter=BM_PlanTimes.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <ctime>
#include <vector>

#include "jump/robot_model.h"
#include "jump_planner/plan.h"
#include "jump_planner/planner_config.h"

namespace {

using namespace jump;
using namespace jump::planner;

double median(std::vector<double> v) {
  if (v.empty()) return -1;
  std::sort(v.begin(), v.end());
  const size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

void BM_PlanTimes(benchmark::State& state) {
  static const RobotModel robot = loadRobotModel(defaultRobotConfigPath());
  static const auto cfg = loadPlannerConfig(defaultPlannerConfigPath());
  const JumpFamily family = static_cast<JumpFamily>(state.range(0));
  std::vector<double> first_s, final_s, final_cpu_s, first_evals;
  int feasible = 0;
  for (auto _ : state) {
    for (uint64_t seed = 1; seed <= 3; ++seed) {
      PlanOptions opt;
      opt.seed = seed;
      opt.threads = 2;
      const auto t0 = std::chrono::steady_clock::now();
      const std::clock_t c0 = std::clock();  // process CPU time, all threads
      const PlanResult r = planJump(robot, cfg, defaultTask(family), opt);
      final_s.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
      final_cpu_s.push_back(static_cast<double>(std::clock() - c0) / CLOCKS_PER_SEC);
      if (r.optimizer.evaluations_to_first_feasible >= 0) {
        first_s.push_back(r.optimizer.seconds_to_first_feasible);
        first_evals.push_back(static_cast<double>(r.optimizer.evaluations_to_first_feasible));
      }
      feasible += r.feasible ? 1 : 0;
    }
  }
  state.counters["first_feasible_s"] = median(first_s);  // -1: no seed reached feasibility
  state.counters["evals_to_first_feasible"] = median(first_evals);
  state.counters["final_s"] = median(final_s);
  state.counters["final_cpu_s"] = median(final_cpu_s);
  state.counters["feasible"] = feasible;
  state.SetLabel(familyName(family));
}
BENCHMARK(BM_PlanTimes)->DenseRange(0, kNumFamilies - 1)->Iterations(1)->UseRealTime()->Unit(benchmark::kSecond);

}  // namespace
