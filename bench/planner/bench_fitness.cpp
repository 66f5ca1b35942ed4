// Fitness evaluations per second per core (one thread), per family, on random designs within the bounds
// (the optimiser's early population) and near a feasible region (late population).
#include <benchmark/benchmark.h>

#include <random>

#include "jump/robot_model.h"
#include "jump_planner/plan.h"
#include "jump_planner/planner_config.h"

namespace {

using namespace jump;
using namespace jump::planner;

void BM_Fitness(benchmark::State& state) {
  static const RobotModel robot = loadRobotModel(defaultRobotConfigPath());
  static const auto cfg = loadPlannerConfig(defaultPlannerConfigPath());
  const JumpFamily family = static_cast<JumpFamily>(state.range(0));
  const auto problem = makeJumpProblem(robot, cfg, defaultTask(family));
  std::mt19937_64 gen(7);
  const int D = problem->dimension();
  std::vector<std::vector<double>> xs(256, std::vector<double>(D));
  for (auto& x : xs)
    for (int j = 0; j < D; ++j)
      x[j] = std::uniform_real_distribution<double>(problem->lowerBounds()[j], problem->upperBounds()[j])(gen);
  size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(problem->evaluate(xs[i++ % xs.size()].data()));
  }
  state.SetItemsProcessed(state.iterations());
  state.SetLabel(familyName(family));
}
BENCHMARK(BM_Fitness)->DenseRange(0, kNumFamilies - 1)->Unit(benchmark::kMicrosecond);

}  // namespace
