// The planner config loads, and an invalid one is refused with every problem listed.
#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>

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
  std::ifstream in(defaultPlannerConfigPath());
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  auto replace = [&](const std::string& a, const std::string& b) {
    const auto pos = text.find(a);
    ASSERT_NE(pos, std::string::npos) << a;
    text.replace(pos, a.size(), b);
  };
  replace("mu_plan: 0.5", "mu_plan: -3");
  replace("beta: 1000.0", "beta: lots");
  replace("friction_cone, contact_force, validity]", "friction_cone, contact_force, obstacle]");
  const std::string path = testing::TempDir() + "/bad_planner.yaml";
  std::ofstream(path) << text;
  try {
    loadPlannerConfig(path);
    FAIL() << "accepted an invalid config";
  } catch (const ConfigError& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("margins.mu_plan"), std::string::npos) << msg;
    EXPECT_NE(msg.find("fitness.beta"), std::string::npos) << msg;
    EXPECT_NE(msg.find("listed twice"), std::string::npos) << msg;
  }
  std::remove(path.c_str());
}

TEST(PlannerConfig, FitnessModeNamesRoundTrip) {
  for (FitnessMode m : {FitnessMode::kPriority, FitnessMode::kFlatPenalty, FitnessMode::kFeasibilityRules})
    EXPECT_EQ(fitnessModeFromName(fitnessModeName(m)), m);
  EXPECT_THROW(fitnessModeFromName("lexicographic"), std::invalid_argument);
}

}  // namespace
}  // namespace jump::planner
