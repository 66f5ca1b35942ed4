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

// families.<family>.long_bounds: plain tasks beyond `beyond` take its class; obstacle tasks keep theirs.
TEST(PlannerConfig, LongBoundsApplyToPlainTasksBeyondTheirDistance) {
  const auto cfg = test::config();
  const FamilyConfig& front = cfg->family(JumpFamily::kFrontJump);
  ASSERT_FALSE(front.long_bounds_name.empty());
  ASSERT_LT(front.long_beyond, 0.8);
  EXPECT_EQ(cfg->boundsName(JumpFamily::kFrontJump, 0.8, false), front.long_bounds_name);
  EXPECT_EQ(cfg->boundsName(JumpFamily::kFrontJump, front.long_beyond, false), front.bounds_name);
  EXPECT_EQ(cfg->boundsName(JumpFamily::kFrontJump, 0.8, true), cfg->obstacle_bounds.at(front.bounds_name));
  EXPECT_EQ(cfg->boundsName(JumpFamily::kFrontJump, 0.8, true, true), cfg->over_bounds.at(front.bounds_name));
  EXPECT_TRUE(cfg->family(JumpFamily::kRearJump).long_bounds_name.empty());
  EXPECT_EQ(cfg->boundsName(JumpFamily::kRearJump, -0.8, false), cfg->family(JumpFamily::kRearJump).bounds_name);
}

TEST(PlannerConfig, LongBoundsAreValidated) {
  const std::string shipped = "  front_jump: {push_last: rear, bounds: jump, long_bounds: {beyond: 0.55, bounds: jump_long}}";
  jump::test::expectRefusals(defaultPlannerConfigPath(), loadPlannerConfig, {
      {shipped, "  front_jump: {push_last: rear, bounds: jump, long_bounds: {beyon: 0.55, bounds: jump_long}}",
       "unknown key families.front_jump.long_bounds.beyon"},
      {shipped, "  front_jump: {push_last: rear, bounds: jump, long_bounds: {beyond: far, bounds: jump_long}}",
       "families.front_jump.long_bounds.beyond is not a number"},
      {shipped, "  front_jump: {push_last: rear, bounds: jump, long_bounds: {beyond: 0.0, bounds: jump_long}}",
       "families.front_jump.long_bounds.beyond"},
      {shipped, "  front_jump: {push_last: rear, bounds: jump, long_bounds: {beyond: 0.55, bounds: jump_lng}}",
       "families.front_jump.long_bounds.bounds: names no entry of 'bounds'"},
      {shipped, "  front_jump: {push_last: rear, bounds: jump, long_bounds: {beyond: 0.55, bounds: yaw}}",
       "families.front_jump.long_bounds.bounds: needs the layout of the family's class"},
      {"  yaw_spin: {push_last: all, bounds: yaw}",
       "  yaw_spin: {push_last: all, bounds: yaw, long_bounds: {beyond: 0.5, bounds: yaw}}",
       "families.yaw_spin.long_bounds: yaw_spin lands where it starts"}});
}

TEST(PlannerConfig, FitnessModeNamesRoundTrip) {
  for (FitnessMode m : {FitnessMode::kPriority, FitnessMode::kFlatPenalty, FitnessMode::kFeasibilityRules})
    EXPECT_EQ(fitnessModeFromName(fitnessModeName(m)), m);
  EXPECT_THROW(fitnessModeFromName("lexicographic"), std::invalid_argument);
}

}  // namespace
}  // namespace jump::planner
