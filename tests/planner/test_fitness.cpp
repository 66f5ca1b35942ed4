// Priority fitness (paper Eq. 13 / Algorithm 2): a violation of a higher tier always outweighs any set of
// lower ones; feasible plans score their energy; the modes are a switch.
#include <gtest/gtest.h>

#include "formulation/fitness.h"
#include "planner_test_support.h"

namespace jump::planner {
namespace {

AllViolations none() { return AllViolations{}; }

TEST(PriorityFitness, HigherTierAlwaysOutweighsAnyLowerOnes) {
  const PlannerConfig& cfg = *test::config();
  for (int tier = 1; tier < kNumConstraintGroups; ++tier) {
    AllViolations high = none(), low = none();
    high[static_cast<int>(cfg.tiers[tier])][0] = 1e-6;  // barely violated
    for (int lower = 0; lower < tier; ++lower)
      for (int j = 0; j < kConstraintsPerGroup; ++j) low[static_cast<int>(cfg.tiers[lower])][j] = 1e12;
    // Every lower constraint violated enormously, and even the same tier's j = 0 slot.
    const Evaluation eh = scoreViolations(cfg, FitnessMode::kPriority, high, 10);
    const Evaluation el = scoreViolations(cfg, FitnessMode::kPriority, low, 10);
    EXPECT_GT(eh.fitness, el.fitness) << "tier " << tier;
    EXPECT_EQ(eh.worst_tier, tier);
    EXPECT_EQ(el.worst_tier, tier - 1);
  }
}

TEST(PriorityFitness, GrowsWithTheViolationWithinATier) {
  const PlannerConfig& cfg = *test::config();
  AllViolations a = none(), b = none();
  a[static_cast<int>(ConstraintGroup::kJointTorque)][2] = 0.1;
  b[static_cast<int>(ConstraintGroup::kJointTorque)][2] = 0.2;
  EXPECT_LT(scoreViolations(cfg, FitnessMode::kPriority, a, 0).fitness,
            scoreViolations(cfg, FitnessMode::kPriority, b, 0).fitness);
}

TEST(PriorityFitness, FeasibleScoresEnergyBelowEveryInfeasible) {
  const PlannerConfig& cfg = *test::config();
  const Evaluation f = scoreViolations(cfg, FitnessMode::kPriority, none(), 250.0);
  EXPECT_TRUE(f.feasible);
  EXPECT_DOUBLE_EQ(f.fitness, 250.0);
  EXPECT_EQ(f.total_violation, 0.0);
  for (FitnessMode m : {FitnessMode::kPriority, FitnessMode::kFlatPenalty, FitnessMode::kFeasibilityRules}) {
    AllViolations v = none();
    v[static_cast<int>(ConstraintGroup::kContactForce)][0] = 1e-8;
    const Evaluation e = scoreViolations(cfg, m, v, 1.0);
    EXPECT_FALSE(e.feasible);
    EXPECT_GT(e.fitness, f.fitness) << fitnessModeName(m);
    EXPECT_GT(e.total_violation, 0.0);
  }
}

TEST(PriorityFitness, ViolatedGroupsAreNamedHighestFirst) {
  const PlannerConfig& cfg = *test::config();
  AllViolations v = none();
  v[static_cast<int>(ConstraintGroup::kFrictionCone)][0] = 1;
  v[static_cast<int>(ConstraintGroup::kObstacle)][2] = 1;
  const auto names = violatedGroups(cfg, v);
  ASSERT_EQ(names.size(), 2u);
  const bool obstacle_higher = cfg.tier_of[static_cast<int>(ConstraintGroup::kObstacle)] >
                               cfg.tier_of[static_cast<int>(ConstraintGroup::kFrictionCone)];
  EXPECT_EQ(names[0], obstacle_higher ? "obstacle" : "friction_cone");
  EXPECT_EQ(names[1], obstacle_higher ? "friction_cone" : "obstacle");
}

}  // namespace
}  // namespace jump::planner
