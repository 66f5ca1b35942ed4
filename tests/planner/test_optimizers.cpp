// The hand-written DE variants: they minimise a simple function, stop on budget and target, and a run is
// bit-identical from its seed whatever the thread count.
#include <gtest/gtest.h>

#include <cmath>

#include "jump_planner/optimizer.h"
#include "planner_test_support.h"

namespace jump::planner {
namespace {

class Sphere : public Problem {
 public:
  explicit Sphere(int d) : lo_(d, -5.0), hi_(d, 5.0) {}
  int dimension() const override { return static_cast<int>(lo_.size()); }
  const std::vector<double>& lowerBounds() const override { return lo_; }
  const std::vector<double>& upperBounds() const override { return hi_; }
  Evaluation evaluate(const double* x) const override {
    Evaluation e;
    for (int i = 0; i < dimension(); ++i) e.fitness += (x[i] - 1.0) * (x[i] - 1.0);
    e.feasible = true;
    e.energy = e.fitness;
    return e;
  }
  std::string name() const override { return "sphere"; }

 private:
  std::vector<double> lo_, hi_;
};

class DeVariants : public testing::TestWithParam<std::string> {};

TEST_P(DeVariants, MinimisesASphereAndStopsOnBudget) {
  const Sphere sphere(6);
  OptimizerSettings s;
  s.max_evaluations = 30000;
  s.seed = 3;
  s.threads = 2;
  const OptimizerResult r = makeOptimizer(GetParam())->minimize(sphere, s);
  EXPECT_LT(r.best.fitness, 1e-3) << GetParam();
  EXPECT_LE(r.evaluations, s.max_evaluations);
  EXPECT_EQ(r.stop_reason, "budget");
  ASSERT_FALSE(r.history.empty());
  for (size_t i = 1; i < r.history.size(); ++i) EXPECT_LT(r.history[i].best_fitness, r.history[i - 1].best_fitness);
  EXPECT_EQ(r.evaluations_to_first_feasible, 1);
}

TEST_P(DeVariants, StopsOnTarget) {
  const Sphere sphere(4);
  OptimizerSettings s;
  s.max_evaluations = 100000;
  s.target_fitness = 1e-2;
  const OptimizerResult r = makeOptimizer(GetParam())->minimize(sphere, s);
  EXPECT_EQ(r.stop_reason, "target");
  EXPECT_LT(r.evaluations, 100000);
}

TEST_P(DeVariants, SameSeedSameResultWithOneOrTwoThreads) {
  JumpProblem problem(test::robot(), test::config(), defaultTask(JumpFamily::kBackFlip), FitnessMode::kPriority);
  OptimizerSettings s;
  s.max_evaluations = 1500;
  s.seed = 42;
  s.threads = 1;
  const OptimizerResult a = makeOptimizer(GetParam())->minimize(problem, s);
  s.threads = 2;
  const OptimizerResult b = makeOptimizer(GetParam())->minimize(problem, s);
  ASSERT_EQ(a.best_x.size(), b.best_x.size());
  for (size_t i = 0; i < a.best_x.size(); ++i) EXPECT_EQ(a.best_x[i], b.best_x[i]) << i;  // bit-identical
  EXPECT_EQ(a.best.fitness, b.best.fitness);
  EXPECT_EQ(a.history.size(), b.history.size());
  s.seed = 43;
  const OptimizerResult c = makeOptimizer(GetParam())->minimize(problem, s);
  EXPECT_NE(a.best_x, c.best_x);
}

INSTANTIATE_TEST_SUITE_P(All, DeVariants, testing::Values("de", "sade", "lshade", "jso"));

TEST(OptimizerFactory, RefusesAnUnknownNameWithTheList) {
  try {
    makeOptimizer("simulated_annealing");
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("lshade"), std::string::npos);
  }
  const auto names = optimizerNames();
  EXPECT_GE(names.size(), 4u);
}

}  // namespace
}  // namespace jump::planner
