// Warm start from a library: which designs seed the population, and that seeding carries a known design in.
#include <gtest/gtest.h>

#include "jump_planner/online_plan.h"
#include "jump_planner/plan.h"
#include "planner_test_support.h"

namespace jump::planner {
namespace {

LibraryEntry entry(const std::string& id, JumpFamily family, double distance, std::vector<double> design,
                   bool feasible = true) {
  LibraryEntry e;
  e.id = id;
  e.task = defaultTask(family);
  e.task.distance = distance;
  e.feasible = feasible;
  e.optimal_design = std::move(design);
  return e;
}

TEST(WarmStart, NearestEntriesOfTheFamilyAndLayoutFirstTheirInterpolationAhead) {
  LibraryIndex index;
  index.entries = {entry("far", JumpFamily::kFrontJump, 0.6, {6, 6}), entry("a", JumpFamily::kFrontJump, 0.3, {3, 3}),
                   entry("b", JumpFamily::kFrontJump, 0.4, {4, 5}), entry("rear", JumpFamily::kRearJump, -0.35, {9, 9}),
                   entry("bad", JumpFamily::kFrontJump, 0.35, {1, 1}, false),
                   entry("other_dim", JumpFamily::kFrontJump, 0.35, {1, 1, 1})};
  JumpTask task = defaultTask(JumpFamily::kFrontJump);
  task.distance = 0.325;  // a quarter of the way from a to b
  const auto d = warmStartDesigns(index, task, 2, 3);
  ASSERT_EQ(d.size(), 3u);
  EXPECT_NEAR(d[0][0], 3.25, 1e-12);  // interpolated by distance: 0.75 a + 0.25 b
  EXPECT_NEAR(d[0][1], 3.5, 1e-12);
  EXPECT_EQ(d[1], (std::vector<double>{3, 3}));
  EXPECT_EQ(d[2], (std::vector<double>{4, 5}));
  // Beyond the farthest entry: extrapolated along the line from b to it (0.65 m: a quarter of their spacing on).
  task.distance = 0.65;
  const auto beyond = warmStartDesigns(index, task, 2, 2);
  EXPECT_NEAR(beyond[0][0], 6.5, 1e-9);
  EXPECT_NEAR(beyond[0][1], 6.25, 1e-9);
  // A task the library holds: its own design first, no interpolation.
  task.distance = 0.3;
  EXPECT_EQ(warmStartDesigns(index, task, 2, 1).front(), (std::vector<double>{3, 3}));
  // Another family or layout: nothing.
  task.num_obstacles = 1;
  task.obstacles[0] = Obstacle{Obstacle::Kind::kGround, 0.1, 0.15, 0.05};
  EXPECT_TRUE(warmStartDesigns(index, task, 2, 3).empty());
}

TEST(WarmStart, AFeasibleDesignSeededIsFeasibleInTheFirstGeneration) {
  // Plan a front jump cold, then the same task warm-started from its own design: feasible from the initial
  // population on (a cold start needs thousands of evaluations), whatever the thread count.
  const PlanOptions o = test::lshadeOptions(30000, 3);
  const JumpTask task = defaultTask(JumpFamily::kFrontJump);
  const PlanResult cold = planJump(test::robot(), test::config(), task, o);
  ASSERT_TRUE(cold.feasible);
  ASSERT_GT(cold.optimizer.evaluations_to_first_feasible, 500);
  LibraryIndex index;
  index.entries = {cold.toLibraryEntry(task, "front", "front.traj")};
  PlanOptions w = o;
  w.budget = 2000;
  w.initial_designs = warmStartDesigns(index, task, static_cast<int>(cold.design.size()), 8);
  const PlanResult warm = planJump(test::robot(), test::config(), task, w);
  EXPECT_GE(warm.optimizer.evaluations_to_first_feasible, 1);
  EXPECT_LE(warm.optimizer.evaluations_to_first_feasible, 500);
  // The run keeps the seeded design's coarse-grid energy or betters it; the fine-grid energy reported may differ
  // from the coarse one by a hair.
  EXPECT_LE(warm.energy_j, cold.energy_j * 1.001);
  w.threads = 1;
  const PlanResult one = planJump(test::robot(), test::config(), task, w);
  EXPECT_EQ(one.design, warm.design);
}

TEST(WarmStart, AHeldOutTaskIsFeasibleWithinABudgetTooSmallForAColdStart) {
  // A two-entry library of front jumps planned cold (0.3 and 0.42 m); the 0.36 m jump between them, with the
  // shipped warm_start section, is feasible within 1500 evaluations (a cold start needs ~25 000,
  // docs/library.md "Warm start"), the same design on 1 and 2 threads.
  const PlanOptions o = test::lshadeOptions(30000, 3);
  LibraryIndex index;
  for (double distance : {0.3, 0.42}) {
    JumpTask t = defaultTask(JumpFamily::kFrontJump);
    t.distance = distance;
    const PlanResult r = planJump(test::robot(), test::config(), t, o);
    ASSERT_TRUE(r.feasible) << distance;
    index.entries.push_back(r.toLibraryEntry(t, "front_" + std::to_string(distance), "front.traj"));
  }
  JumpTask held_out = defaultTask(JumpFamily::kFrontJump);
  held_out.distance = 0.36;
  PlanOptions small = o;
  small.budget = 1500;
  EXPECT_FALSE(planJump(test::robot(), test::config(), held_out, small).feasible);
  small.initial_designs = libraryWarmStart(test::robot(), test::config(), index, held_out, small.fitness_mode, 0);
  ASSERT_EQ(small.initial_designs.size(), 3u);  // the interpolant and both entries (warm_start.count 3)
  const PlanResult warm = planJump(test::robot(), test::config(), held_out, small);
  EXPECT_TRUE(warm.feasible);
  EXPECT_GE(warm.optimizer.evaluations_to_first_feasible, 1);
  small.threads = 1;
  EXPECT_EQ(planJump(test::robot(), test::config(), held_out, small).design, warm.design);
}

TEST(WarmStart, DesignsThatLeadNowhereHandTheBudgetToAColdRun) {
  // A warm start from the bounds' lower corner finds nothing feasible within warm_start.patience evaluations;
  // the rest of the budget plans cold and finds the plan.
  ASSERT_GT(test::config()->warm_patience, 0);
  const JumpTask task = defaultTask(JumpFamily::kFrontJump);
  PlanOptions o = test::lshadeOptions(30000, 3);
  o.initial_designs = {makeJumpProblem(test::robot(), test::config(), task, o.fitness_mode)->lowerBounds()};
  const PlanResult r = planJump(test::robot(), test::config(), task, o);
  EXPECT_TRUE(r.feasible);
  EXPECT_EQ(r.evaluations, 30000);
  EXPECT_GT(r.optimizer.evaluations_to_first_feasible, test::config()->warm_patience);
  EXPECT_EQ(r.optimizer.stop_reason, "budget");
}

}  // namespace
}  // namespace jump::planner
