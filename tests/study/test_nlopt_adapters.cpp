// The NLopt adapters on analytic problems: they solve, respect the budget, record the run like the DE
// optimizers, reproduce from a seed, and report GN_AGS on n > 10 as not applicable.
#include <gtest/gtest.h>

#include <algorithm>
#include <thread>

#include "analytic_problems.h"
#include "jump_planner/nlopt_optimizer.h"

namespace jump::planner {
namespace {

using testing::ConstrainedSphere;
using testing::Rosenbrock;

OptimizerSettings settingsWith(long budget, uint64_t seed) {
  OptimizerSettings s;
  s.max_evaluations = budget;
  s.seed = seed;
  s.threads = 1;
  return s;
}

std::vector<std::string> runnableOn12D() {
  std::vector<std::string> names = nloptOptimizerNames();
  names.erase(std::remove(names.begin(), names.end(), "nlopt_ags"), names.end());
  return names;
}

TEST(NloptAdapters, NamesAreKnownAndUnknownNamesGiveNull) {
  const auto names = nloptOptimizerNames();
  for (const char* expected : {"nlopt_isres", "nlopt_isres_con", "nlopt_esch", "nlopt_crs2_lm", "nlopt_direct_l",
                               "nlopt_direct_l_rand", "nlopt_mlsl_lds", "nlopt_auglag_isres", "nlopt_ags"})
    EXPECT_NE(std::find(names.begin(), names.end(), expected), names.end()) << expected;
  for (const auto& n : names) {
    auto opt = makeNloptOptimizer(n);
    ASSERT_NE(opt, nullptr) << n;
    EXPECT_EQ(opt->name(), n);
  }
  EXPECT_EQ(makeNloptOptimizer("lshade"), nullptr);
  EXPECT_EQ(makeNloptOptimizer("nlopt_nonsense"), nullptr);
}

// Each solver reaches what it is known to reach on an analytic problem at a given budget (measured
// once; a broken adapter - wrong bounds, objective, constraint or stop - misses by far). DIRECT-L is
// deterministic and stalls at 0.5 on the penalised sphere (the infeasible side is a cliff of 1e3), so it
// is held to the unconstrained Rosenbrock function instead.
struct Expectation {
  const char* solver;
  bool constrained_sphere;  // else Rosenbrock 4-D
  long budget;
  double tolerance;         // above the optimum
};
TEST(NloptAdapters, EverySolverReachesItsKnownAccuracy) {
  const Expectation table[] = {
      {"nlopt_isres", true, 8000, 0.03},         {"nlopt_isres_con", true, 8000, 0.03},
      {"nlopt_esch", true, 8000, 0.05},          {"nlopt_crs2_lm", true, 8000, 1e-3},
      {"nlopt_mlsl_lds", true, 8000, 1e-3},      {"nlopt_auglag_isres", true, 30000, 0.02},
      {"nlopt_direct_l_rand", true, 30000, 0.01}, {"nlopt_direct_l", false, 8000, 1e-4},
      {"nlopt_direct_l_rand", false, 8000, 1e-4}, {"nlopt_crs2_lm", false, 8000, 1e-4},
      {"nlopt_isres", false, 30000, 0.05},
  };
  for (const auto& t : table) {
    ConstrainedSphere sphere(4);
    Rosenbrock rosenbrock(4);
    const Problem& problem = t.constrained_sphere ? static_cast<const Problem&>(sphere) : rosenbrock;
    const double optimum = t.constrained_sphere ? sphere.optimum() : 0.0;
    const auto r = makeNloptOptimizer(t.solver)->minimize(problem, settingsWith(t.budget, 3));
    EXPECT_TRUE(r.best.feasible) << t.solver << " stop " << r.stop_reason;
    EXPECT_LT(r.best.fitness, optimum + t.tolerance) << t.solver << " on " << problem.name();
    EXPECT_GE(r.best.fitness, optimum - 1e-9) << t.solver;
    EXPECT_EQ(r.best.fitness, problem.evaluate(r.best_x.data()).fitness) << t.solver;
  }
}

// Every solver (AGS aside) gets feasible and far below the infeasible level on the penalised sphere.
TEST(NloptAdapters, EverySolverFindsFeasiblePoints) {
  for (const auto& name : runnableOn12D()) {
    ConstrainedSphere problem(4);
    const auto r = makeNloptOptimizer(name)->minimize(problem, settingsWith(2000, 9));
    EXPECT_TRUE(r.best.feasible) << name;
    EXPECT_LT(r.best.fitness, 0.6) << name;
  }
}

// Budget, evaluation count and the recorded history agree with what the problem saw.
TEST(NloptAdapters, RecordsRunLikeTheDeOptimizers) {
  for (const auto& name : runnableOn12D()) {
    ConstrainedSphere problem(6);
    const long budget = 1500;
    const auto r = makeNloptOptimizer(name)->minimize(problem, settingsWith(budget, 11));
    EXPECT_LE(r.evaluations, budget) << name;
    EXPECT_GT(r.evaluations, 0) << name;
    EXPECT_EQ(r.evaluations, problem.calls()) << name;
    ASSERT_FALSE(r.history.empty()) << name;
    EXPECT_EQ(r.history.front().evaluations, 1) << name;
    for (size_t i = 1; i < r.history.size(); ++i) {
      EXPECT_LT(r.history[i].best_fitness, r.history[i - 1].best_fitness) << name;
      EXPECT_GT(r.history[i].evaluations, r.history[i - 1].evaluations) << name;
    }
    EXPECT_EQ(r.history.back().best_fitness, r.best.fitness) << name;
    if (r.best.feasible) {
      EXPECT_GE(r.evaluations_to_first_feasible, 1) << name;
      EXPECT_LE(r.evaluations_to_first_feasible, r.evaluations) << name;
      EXPECT_GE(r.seconds_to_first_feasible, 0) << name;
      EXPECT_LE(r.seconds_to_first_feasible, r.seconds) << name;
    }
    EXPECT_FALSE(r.stop_reason.empty()) << name;
  }
}

TEST(NloptAdapters, BudgetStopsTheRun) {
  Rosenbrock problem(8);
  const auto r = makeNloptOptimizer("nlopt_isres")->minimize(problem, settingsWith(700, 1));
  EXPECT_EQ(r.evaluations, 700);
  EXPECT_EQ(r.stop_reason, "budget");
}

TEST(NloptAdapters, SameSeedReproducesDifferentSeedDiffers) {
  for (const auto& name : runnableOn12D()) {
    ConstrainedSphere problem(5);
    const auto a = makeNloptOptimizer(name)->minimize(problem, settingsWith(1200, 42));
    const auto b = makeNloptOptimizer(name)->minimize(problem, settingsWith(1200, 42));
    EXPECT_EQ(a.best_x, b.best_x) << name;
    EXPECT_EQ(a.evaluations, b.evaluations) << name;
    ASSERT_EQ(a.history.size(), b.history.size()) << name;
    for (size_t i = 0; i < a.history.size(); ++i)
      EXPECT_EQ(a.history[i].best_fitness, b.history[i].best_fitness) << name;
    // DIRECT-L ignores x0 and draws no random numbers: the study reports it as deterministic. The others
    // depend on the seed (MLSL-LDS only through x0, the start of its first local search: Sobol points).
    const auto c = makeNloptOptimizer(name)->minimize(problem, settingsWith(1200, 43));
    if (name == "nlopt_direct_l")
      EXPECT_EQ(a.best_x, c.best_x) << name;
    else
      EXPECT_NE(a.best_x, c.best_x) << name;
  }
}

// NLopt's RNG is thread_local in this build: concurrent runs reproduce the serial ones.
TEST(NloptAdapters, ConcurrentRunsMatchSerialRuns) {
  ConstrainedSphere problem(5);
  const auto serial1 = makeNloptOptimizer("nlopt_crs2_lm")->minimize(problem, settingsWith(2000, 7));
  const auto serial2 = makeNloptOptimizer("nlopt_isres")->minimize(problem, settingsWith(2000, 8));
  OptimizerResult par1, par2;
  std::thread t1([&] { par1 = makeNloptOptimizer("nlopt_crs2_lm")->minimize(problem, settingsWith(2000, 7)); });
  std::thread t2([&] { par2 = makeNloptOptimizer("nlopt_isres")->minimize(problem, settingsWith(2000, 8)); });
  t1.join();
  t2.join();
  EXPECT_EQ(serial1.best_x, par1.best_x);
  EXPECT_EQ(serial2.best_x, par2.best_x);
}

TEST(NloptAdapters, AgsRefusesTwelveDimensionsAsNotApplicable) {
  ConstrainedSphere problem(12);
  const auto r = makeNloptOptimizer("nlopt_ags")->minimize(problem, settingsWith(1000, 1));
  EXPECT_EQ(r.stop_reason.rfind("not applicable", 0), 0u) << r.stop_reason;
  EXPECT_EQ(r.evaluations, 0);
  EXPECT_EQ(problem.calls(), 0);
  EXPECT_TRUE(r.history.empty());
  EXPECT_EQ(r.evaluations_to_first_feasible, -1);
}

TEST(NloptAdapters, AgsSolvesLowDimensionalProblem) {
  Rosenbrock problem(2);
  const auto r = makeNloptOptimizer("nlopt_ags")->minimize(problem, settingsWith(3000, 1));
  EXPECT_GT(r.evaluations, 0) << r.stop_reason;
  EXPECT_LT(r.best.fitness, 1e-2) << r.stop_reason;
}

TEST(NloptAdapters, TargetAndStagnationStopEarly) {
  ConstrainedSphere problem(4);
  auto s = settingsWith(20000, 5);
  s.target_fitness = 0.5;
  const auto t = makeNloptOptimizer("nlopt_crs2_lm")->minimize(problem, s);
  EXPECT_EQ(t.stop_reason, "target");
  EXPECT_LE(t.best.fitness, 0.5);
  EXPECT_LT(t.evaluations, 20000);

  auto g = settingsWith(20000, 5);
  g.stagnation_evaluations = 300;
  const auto st = makeNloptOptimizer("nlopt_esch")->minimize(problem, g);
  EXPECT_EQ(st.stop_reason, "stagnation");
  EXPECT_GE(st.evaluations - st.history.back().evaluations, 300);
}

TEST(NloptAdapters, RejectsNonPositiveBudget) {
  ConstrainedSphere problem(3);
  EXPECT_THROW(makeNloptOptimizer("nlopt_isres")->minimize(problem, settingsWith(0, 1)), std::invalid_argument);
}

}  // namespace
}  // namespace jump::planner
