// The adapters and the study runner on the real jump problem (small budgets): every NLopt solver runs
// without error within the budget, records a consistent best, reproduces from its seed, and GN_AGS is
// not applicable to the 12-D design vector.
#include <gtest/gtest.h>

#include "jump/robot_model.h"
#include "jump_planner/nlopt_optimizer.h"
#include "jump_planner/plan.h"
#include "jump_planner/study_report.h"
#include "jump_planner/study_runner.h"

namespace jump::planner {
namespace {

class JumpProblemStudy : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    robot_ = new RobotModel(loadRobotModel(defaultRobotConfigPath()));
    config_ = new std::shared_ptr<const PlannerConfig>(loadPlannerConfig(defaultPlannerConfigPath()));
  }
  static void TearDownTestSuite() {
    delete robot_;
    delete config_;
  }
  std::unique_ptr<Problem> problem(JumpFamily f, FitnessMode mode = FitnessMode::kPriority) const {
    return makeJumpProblem(*robot_, *config_, defaultTask(f), mode);
  }
  static RobotModel* robot_;
  static std::shared_ptr<const PlannerConfig>* config_;
};
RobotModel* JumpProblemStudy::robot_ = nullptr;
std::shared_ptr<const PlannerConfig>* JumpProblemStudy::config_ = nullptr;

TEST_F(JumpProblemStudy, EveryNloptSolverRunsOnTheFrontJump) {
  const auto p = problem(JumpFamily::kFrontJump);
  for (const auto& name : nloptOptimizerNames()) {
    OptimizerSettings s;
    s.max_evaluations = 400;
    s.seed = 2;
    const auto r = makeNloptOptimizer(name)->minimize(*p, s);
    if (name == "nlopt_ags") {
      EXPECT_EQ(r.stop_reason.rfind("not applicable", 0), 0u) << r.stop_reason;
      EXPECT_EQ(r.evaluations, 0);
      continue;
    }
    EXPECT_EQ(r.stop_reason.find("error"), std::string::npos) << name << ": " << r.stop_reason;
    EXPECT_EQ(r.stop_reason.find("failure"), std::string::npos) << name << ": " << r.stop_reason;
    EXPECT_GT(r.evaluations, 0) << name;
    EXPECT_LE(r.evaluations, 400) << name;
    ASSERT_EQ(r.best_x.size(), static_cast<size_t>(p->dimension())) << name;
    for (int i = 0; i < p->dimension(); ++i) {
      EXPECT_GE(r.best_x[i], p->lowerBounds()[i]) << name;
      EXPECT_LE(r.best_x[i], p->upperBounds()[i]) << name;
    }
    const Evaluation again = p->evaluate(r.best_x.data());
    EXPECT_EQ(again.fitness, r.best.fitness) << name;
    EXPECT_EQ(again.feasible, r.best.feasible) << name;
    ASSERT_FALSE(r.history.empty()) << name;
    EXPECT_EQ(r.history.back().best_fitness, r.best.fitness) << name;
  }
}

// The yaw spin's design vector is small enough for GN_AGS: there it is a real solver, not a n/a row.
TEST_F(JumpProblemStudy, AgsRunsOnTheYawSpinOnly) {
  const auto yaw = problem(JumpFamily::kYawSpin);
  ASSERT_LE(yaw->dimension(), 10);
  OptimizerSettings s;
  s.max_evaluations = 200;
  const auto r = makeNloptOptimizer("nlopt_ags")->minimize(*yaw, s);
  EXPECT_EQ(r.evaluations, 200) << r.stop_reason;
  EXPECT_EQ(r.stop_reason, "budget");
  const auto flip = problem(JumpFamily::kBackFlip);
  ASSERT_GT(flip->dimension(), 10);
  EXPECT_EQ(makeNloptOptimizer("nlopt_ags")->minimize(*flip, s).stop_reason.rfind("not applicable", 0), 0u);
}

TEST_F(JumpProblemStudy, StudyOnJumpTasksIsReproducibleAcrossWorkerCounts) {
  StudyPlan plan;
  plan.tasks = {{"front_jump", defaultTask(JumpFamily::kFrontJump)}, {"back_flip", defaultTask(JumpFamily::kBackFlip)}};
  plan.arms = {{"nlopt_crs2_lm", "priority"}, {"nlopt_isres", "priority"}, {"lshade", "priority"}, {"lshade", "feasibility_rules"}};
  plan.seeds = 2;
  plan.budget = 600;
  auto makeProblem = [&](const StudyTask& t, const std::string& mode) {
    return makeJumpProblem(*robot_, *config_, t.task, fitnessModeFromName(mode));
  };
  auto makeSolver = [](const std::string& n) { return makeOptimizer(n); };
  plan.workers = 1;
  const auto a = runStudy(plan, makeProblem, makeSolver);
  plan.workers = 2;
  const auto b = runStudy(plan, makeProblem, makeSolver);
  ASSERT_EQ(a.size(), 2u * 4u * 2u);
  for (size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].result.best_x, b[i].result.best_x) << a[i].task << " " << a[i].solver << " " << a[i].seed;
    EXPECT_LE(a[i].result.evaluations, 600);
  }
  EXPECT_EQ(summarizeStudy(a).size(), 8u);
}

}  // namespace
}  // namespace jump::planner
