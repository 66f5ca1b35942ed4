// Cost of the fitness stages (decode, rollout, constraints) on random designs, one thread.
#include <benchmark/benchmark.h>

#include <random>

#include "jump/robot_model.h"
#include "formulation/jump_problem.h"

namespace {

using namespace jump;
using namespace jump::planner;

struct Fixture {
  RobotModel robot = loadRobotModel(defaultRobotConfigPath());
  std::shared_ptr<const PlannerConfig> cfg = loadPlannerConfig(defaultPlannerConfigPath());
  JumpProblem problem{robot, cfg, defaultTask(JumpFamily::kBackFlip), FitnessMode::kPriority};
  std::vector<std::vector<double>> xs;
  Fixture() {
    std::mt19937_64 gen(7);
    xs.assign(256, std::vector<double>(problem.dimension()));
    for (auto& x : xs)
      for (int j = 0; j < problem.dimension(); ++j)
        x[j] = std::uniform_real_distribution<double>(problem.lowerBounds()[j], problem.upperBounds()[j])(gen);
  }
};
Fixture& fx() {
  static Fixture f;
  return f;
}

void BM_Decode(benchmark::State& state) {
  DecodedPlan plan;
  size_t i = 0;
  for (auto _ : state) {
    decodeDesign(fx().problem.setup(), fx().xs[i++ % 256].data(), &plan);
    benchmark::DoNotOptimize(plan.residual);
  }
}
BENCHMARK(BM_Decode)->Unit(benchmark::kMicrosecond);

void BM_DecodeRollout(benchmark::State& state) {
  DecodedPlan plan;
  std::vector<Sample> samples;
  size_t i = 0;
  const auto& cfg = fx().problem.config();
  for (auto _ : state) {
    decodeDesign(fx().problem.setup(), fx().xs[i++ % 256].data(), &plan);
    rollout(fx().problem.setup(), plan, sampleTimes(plan, cfg.stance_dt, cfg.flight_dt), &samples);
    benchmark::DoNotOptimize(samples.data());
  }
}
BENCHMARK(BM_DecodeRollout)->Unit(benchmark::kMicrosecond);

}  // namespace
