// The planner config loads, and an invalid one is refused with every problem listed.
#include <gtest/gtest.h>

#include <array>
#include <string>
#include <vector>

#include "../support/config_edit.h"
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

TEST(PlannerConfig, AMisspeltKeyIsRefusedByItsPath) {
  jump::test::expectRefusals(defaultPlannerConfigPath(), loadPlannerConfig, {
      {"  population: 0", "  populaton: 0", "unknown key solver.populaton"},
      {"  mu_plan: 0.5", "  mu_plan: 0.5\n  mu_plann: 0.5", "unknown key margins.mu_plann"},
      {"    tuck_hip_ramp_factor: 1.6", "    tuck_hip_ramp_factr: 1.6\n    tuck_hip_ramp_factor: 1.6",
       "unknown key obstacle_swing.over.tuck_hip_ramp_factr"},
      {"    tuck: [0.0, 1.0]\n    shape: [-6.0, 6.0]", "    tuck: [0.0, 1.0]\n    tuk: [0.0, 1.0]\n    shape: [-6.0, 6.0]",
       "unknown key bounds.jump.tuk"},
      {"  yaw_spin: {push_last: all, bounds: yaw}", "  yaw_spin: {push_last: all, bounds: yaw}\n  yaw_spinn: {}",
       "unknown key families.yaw_spinn"}});
}

TEST(PlannerConfig, TheWarmStartSectionIsCheckedLikeTheRest) {
  jump::test::expectRefusals(defaultPlannerConfigPath(), loadPlannerConfig, {
      {"  population: 8 ", "  population: 4 ", "warm_start.population: 0 (the solver's rule) or at least 8"},
      {"  spread: [0.001, 0.02]", "  spread: [0.02, 0.001]", "warm_start.spread"},
      {"  seeded_fraction: 1.0", "  seeded_fraction: 1.0\n  seeded_fractoin: 1.0",
       "unknown key warm_start.seeded_fractoin"}});
}

TEST(PlannerConfig, ANonNumberIsRefusedNeverZero) {
  jump::test::expectRefusals(defaultPlannerConfigPath(), loadPlannerConfig, {
      {"  f_zmin: 1.0", "  f_zmin: one", "margins.f_zmin is not a number"},
      {"  budget: 60000", "  budget: 6e4", "solver.budget is not an integer"},
      {"    tuck: [0.0, 1.0]", "    tuck: [0.0, full]", "bounds.jump.tuck must be a list of 2 numbers"},
      {"  tuck_front: [0.0, -1.2, 2.6]", "  tuck_front: [0.0, -1.2, \"\"]", "swing.tuck_front[2] is not a number"},
      {"  flight_rotation_intervals: 12", "  flight_rotation_intervals: 12.5", "sampling.flight_rotation_intervals is not an integer"}});
}

TEST(PlannerConfig, FitnessModeNamesRoundTrip) {
  for (FitnessMode m : {FitnessMode::kPriority, FitnessMode::kFlatPenalty, FitnessMode::kFeasibilityRules})
    EXPECT_EQ(fitnessModeFromName(fitnessModeName(m)), m);
  EXPECT_THROW(fitnessModeFromName("lexicographic"), std::invalid_argument);
}

}  // namespace
}  // namespace jump::planner
