// Group leg_clearance: the segment distance; hand-built postures whose legs intersect give the shortfall of
// the geoms' radii plus the clearance margin, clear ones none; a planned front flip keeps the legs apart in 3-D.
#include <gtest/gtest.h>

#include "constraints/constraints.h"
#include "jump_planner/plan.h"
#include "planner_test_support.h"

namespace jump::planner {
namespace {

TEST(LegClearance, SegmentDistance) {
  // Crossing skew segments 0.05 apart in z, a point against a segment (interior and beyond an end), parallel.
  EXPECT_NEAR(segmentDistance<Vec3>({-1, 0, 0}, {1, 0, 0}, {0, -1, 0.05}, {0, 1, 0.05}), 0.05, 1e-12);
  EXPECT_NEAR(segmentDistance<Vec3>({0.3, 0.2, 0}, {0.3, 0.2, 0}, {0, 0, 0}, {1, 0, 0}), 0.2, 1e-12);
  EXPECT_NEAR(segmentDistance<Vec2>({2, 0}, {2, 0}, {0, 0}, {1, 0}), 1.0, 1e-12);
  EXPECT_NEAR(segmentDistance<Vec2>({0, 0.1}, {1, 0.1}, {0.5, 0}, {3, 0}), 0.1, 1e-12);
  EXPECT_NEAR(segmentDistance<Vec2>({0, 0}, {1, 0}, {1.3, 0.4}, {2, 0.4}), 0.5, 1e-12);
}

// One sample of `family` with the given legs swinging, points placed by hand (B): every leg stands far from
// the others unless moved.
struct HandBuilt {
  std::unique_ptr<TaskSetup> setup;
  DecodedPlan plan;
  std::vector<Sample> samples{1};
  explicit HandBuilt(JumpFamily family) {
    setup = std::make_unique<TaskSetup>(test::robot(), *test::config(), defaultTask(family));
    plan.ok = true;
    Sample& s = samples[0];
    for (int leg = 0; leg < kNumLegs; ++leg) {
      s.contact[leg] = 0;
      // A vertical leg under its hip corner at (+-0.2, +-0.1): legs 0.4 m apart along x, 0.2 m along y.
      const Vec3 hip(frontSign(leg) * 0.2, sideSign(leg) * 0.1, 0.0);
      place(leg, hip, hip + Vec3(0, 0, -0.2), hip + Vec3(0, 0, -0.4));
    }
  }
  void place(int leg, const Vec3& hip, const Vec3& knee, const Vec3& foot) {
    LegPoints& p = samples[0].pts[leg];
    p.hip = hip;
    p.knee = knee;
    p.foot = foot;
  }
  double violation() const {
    const auto c = makeLegClearanceConstraint();
    GroupViolations v{};
    c->evaluate(ConstraintContext{*setup, plan, samples, 0.0}, &v);
    return v[0] + v[1] + v[2] + v[3];
  }
};

// Needed gap between a foot sphere and a thigh axis: both radii and the clearance margin.
double footThighNeed() {
  return test::robot().foot_radius + test::config()->thigh_radius + test::config()->leg_clearance;
}

// The rear leg's foot folded forward to `gap` behind the front thigh's axis at the thigh's mid height.
void rearFootAtFrontThigh(HandBuilt* h, int front, int rear, double gap, double dy = 0.0) {
  const double y = sideSign(rear) * 0.1 + dy;
  h->place(rear, {-0.2, y, 0.0}, {-0.1, y, -0.17}, {0.2 - gap, y, -0.1});
  (void)front;
}

TEST(LegClearance, SagittalRearFootIntoFrontThighGivesTheShortfall) {
  HandBuilt h(JumpFamily::kFrontFlip);
  EXPECT_EQ(h.violation(), 0.0);  // the legs apart
  // RL (the rear pair's representative) against FR (the front pair's) in the x-z plane: the same-side check.
  rearFootAtFrontThigh(&h, kFR, kRL, 0.03);
  EXPECT_NEAR(h.violation(), footThighNeed() - 0.03, 1e-12);
  rearFootAtFrontThigh(&h, kFR, kRL, footThighNeed() + 0.005);
  EXPECT_EQ(h.violation(), 0.0);
  // Both feet planted: not checked (stance legs stand where the task put them).
  rearFootAtFrontThigh(&h, kFR, kRL, 0.03);
  h.samples[0].contact[kFR] = h.samples[0].contact[kRL] = 1;
  EXPECT_EQ(h.violation(), 0.0);
}

TEST(LegClearance, CoarseGridAsksForMore) {
  HandBuilt h(JumpFamily::kBackFlip);
  rearFootAtFrontThigh(&h, kFR, kRL, 0.03);
  const auto c = makeLegClearanceConstraint();
  GroupViolations v{};
  c->evaluate(ConstraintContext{*h.setup, h.plan, h.samples, 0.03}, &v);
  EXPECT_NEAR(v[0], footThighNeed() + 0.003 - 0.03, 1e-12);
}

TEST(LegClearance, FrontalRightAgainstLeftInTheYZPlane) {
  HandBuilt h(JumpFamily::kLeftFlip);
  EXPECT_EQ(h.violation(), 0.0);
  // FR's shank bent inwards so that its foot sits 0.03 m right of RL's (the left pair's) thigh axis in y-z.
  h.place(kFR, {0.2, -0.1, 0.0}, {0.2, -0.1, -0.2}, {0.2, 0.1 - 0.03, -0.1});
  EXPECT_NEAR(h.violation(), footThighNeed() - 0.03, 1e-12);
}

TEST(LegClearance, YawChecksFrontAgainstRearOfASideIn3D) {
  HandBuilt h(JumpFamily::kYawSpin);
  EXPECT_EQ(h.violation(), 0.0);
  rearFootAtFrontThigh(&h, kFR, kRR, 0.03);
  EXPECT_NEAR(h.violation(), footThighNeed() - 0.03, 1e-12);
  // The same foot 0.08 m inboard of the thigh: clear in 3-D (a projection along y would see it touch).
  rearFootAtFrontThigh(&h, kFR, kRR, 0.03, 0.08);
  EXPECT_EQ(h.violation(), 0.0);
}

TEST(LegClearance, PlannedFrontFlipKeepsTheLegsApart) {
  PlanOptions o;
  o.solver = test::config()->default_solver;
  o.seed = 1;
  o.threads = 2;
  o.budget = 30000;
  o.fitness_mode = test::config()->mode;
  const PlanResult r = planJump(test::robot(), test::config(), defaultTask(JumpFamily::kFrontFlip), o);
  ASSERT_TRUE(r.feasible) << (r.violated.empty() ? "" : r.violated[0]);
  for (const auto& [group, sum] : r.group_violation)
    EXPECT_TRUE(group != "leg_clearance" || sum == 0.0) << sum;
  EXPECT_GE(test::minLegGap(r.trajectory), test::config()->leg_clearance - 1e-4);
}

}  // namespace
}  // namespace jump::planner
