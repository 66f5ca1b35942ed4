// The planner config loads, and an invalid one is refused with every problem listed.
#include <gtest/gtest.h>

#include "planner_test_support.h"

namespace jump::planner {
namespace {

TEST(PlannerConfig, ShippedDefaultLoadsWithThePaperOrder) {
  const auto cfg = test::config();
  EXPECT_EQ(cfg->mode, FitnessMode::kPriority);
  EXPECT_DOUBLE_EQ(cfg->beta, 1000.0);
  EXPECT_LE(cfg->mu_plan, 0.5);
  EXPECT_LE(cfg->torque_fraction, 0.8);
  EXPECT_EQ(cfg->tiers.back(), ConstraintGroup::kValidity);
  EXPECT_EQ(cfg->tiers[kNumConstraintGroups - 2], ConstraintGroup::kContactForce);
  for (int g = 0; g < kNumConstraintGroups; ++g) EXPECT_EQ(cfg->tiers[cfg->tier_of[g]], static_cast<ConstraintGroup>(g));
}

TEST(PlannerConfig, InvalidFileListsEveryProblem) {
  std::string text = test::shippedPlannerConfigText();
  auto replace = [&](const std::string& a, const std::string& b) {
    const auto pos = text.find(a);
    ASSERT_NE(pos, std::string::npos) << a;
    text.replace(pos, a.size(), b);
  };
  replace("mu_plan: 0.5", "mu_plan: -3");
  replace("beta: 1000.0", "beta: lots");
  replace("friction_cone, contact_force, validity]", "friction_cone, contact_force, obstacle]");
  test::expectPlannerConfigRefused("bad_planner.yaml", text, {"margins.mu_plan", "fitness.beta", "listed twice"});
}

TEST(PlannerConfig, FitnessModeNamesRoundTrip) {
  for (FitnessMode m : {FitnessMode::kPriority, FitnessMode::kFlatPenalty, FitnessMode::kFeasibilityRules})
    EXPECT_EQ(fitnessModeFromName(fitnessModeName(m)), m);
  EXPECT_THROW(fitnessModeFromName("lexicographic"), std::invalid_argument);
}

}  // namespace
}  // namespace jump::planner
