// Per-evaluation costs behind the solver study's run-time estimate (docs/solver-comparison.md):
//  - BM_JumpEvaluate/<task>: Problem::evaluate of the jump problem at seeded random designs, one
//    benchmark per task of config/study/full.yaml (priority fitness);
//  - BM_NloptAdapterOverhead: an NLopt run (CRS2) on a free 12-D sphere, i.e. what the adapter and NLopt
//    add per evaluation on top of the rollout.
#include <benchmark/benchmark.h>

#include <random>

#include "jump/robot_model.h"
#include "jump_planner/nlopt_optimizer.h"
#include "jump_planner/plan.h"
#include "jump_planner/study_suite.h"

namespace {
using namespace jump;
using namespace jump::planner;

class FreeSphere final : public Problem {
 public:
  int dimension() const override { return 12; }
  const std::vector<double>& lowerBounds() const override { return lo_; }
  const std::vector<double>& upperBounds() const override { return hi_; }
  Evaluation evaluate(const double* x) const override {
    Evaluation e;
    for (int i = 0; i < 12; ++i) e.fitness += x[i] * x[i];
    e.energy = e.fitness;
    e.feasible = true;
    return e;
  }
  std::string name() const override { return "free_sphere_12"; }

 private:
  std::vector<double> lo_ = std::vector<double>(12, -1.0), hi_ = std::vector<double>(12, 1.0);
};

void BM_NloptAdapterOverhead(benchmark::State& state) {
  FreeSphere problem;
  OptimizerSettings s;
  s.max_evaluations = 20000;
  long evaluations = 0;
  for (auto _ : state) {
    const auto r = makeNloptOptimizer("nlopt_crs2_lm")->minimize(problem, s);
    evaluations += r.evaluations;
    benchmark::DoNotOptimize(r.best.fitness);
  }
  state.SetItemsProcessed(evaluations);  // evaluations per second of the adapter + NLopt alone
}
BENCHMARK(BM_NloptAdapterOverhead)->Unit(benchmark::kMillisecond);

void BM_JumpEvaluate(benchmark::State& state, StudyTask task) {
  static const RobotModel robot = loadRobotModel(defaultRobotConfigPath());
  static const auto config = loadPlannerConfig(defaultPlannerConfigPath());
  const auto problem = makeJumpProblem(robot, config, task.task, FitnessMode::kPriority);
  std::mt19937_64 rng(1);
  const int n = problem->dimension();
  std::vector<std::vector<double>> designs(256, std::vector<double>(static_cast<size_t>(n)));
  for (auto& d : designs)
    for (int i = 0; i < n; ++i)
      d[i] = std::uniform_real_distribution<double>(problem->lowerBounds()[i], problem->upperBounds()[i])(rng);
  size_t k = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(problem->evaluate(designs[k++ % designs.size()].data()).fitness);
  }
  state.SetItemsProcessed(static_cast<int64_t>(state.iterations()));
}

// One benchmark per task of the full suite.
const bool kRegistered = [] {
  for (const auto& t : loadStudySuite(studySuitePath("full")).tasks)
    benchmark::RegisterBenchmark(("BM_JumpEvaluate/" + t.name).c_str(), BM_JumpEvaluate, t)
        ->Unit(benchmark::kMicrosecond);
  return true;
}();

}  // namespace
