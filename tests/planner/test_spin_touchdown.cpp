// The yaw spin's touchdown aim (swing.spin_overshoot, docs/planner.md "Yaw spin touchdown"): the touchdown yaw
// is short of the target by the overshoot measured in MuJoCo at the plan's touchdown yaw rate, with the sign of
// the spin; the table interpolates linearly, and the config refuses a table that is not increasing.
#include <cmath>
#include <gtest/gtest.h>

#include "formulation/plan_outputs.h"
#include "planner_test_support.h"

namespace jump::planner {
namespace {

TEST(SpinOvershoot, InterpolatesTheKnotsWithTheSignOfTheRate) {
  PlannerConfig cfg = *test::config();
  cfg.spin_overshoot = {{2.0, 0.1}, {4.0, 0.5}};
  EXPECT_DOUBLE_EQ(spinOvershoot(cfg, 0.0), 0.0);
  EXPECT_NEAR(spinOvershoot(cfg, 1.0), 0.05, 1e-12);  // from (0, 0) to the first knot
  EXPECT_NEAR(spinOvershoot(cfg, 2.0), 0.1, 1e-12);
  EXPECT_NEAR(spinOvershoot(cfg, 3.0), 0.3, 1e-12);
  EXPECT_NEAR(spinOvershoot(cfg, 5.0), 0.7, 1e-12);    // past the last knot along the last segment
  EXPECT_NEAR(spinOvershoot(cfg, -3.0), -0.3, 1e-12);  // clockwise spin: overshoot clockwise
  cfg.spin_overshoot.clear();
  EXPECT_DOUBLE_EQ(spinOvershoot(cfg, 9.0), 0.0);  // empty: aim at the target
}

TEST(SpinOvershoot, ShippedTableInterpolatesTheMeasuredStopsAndGrowsWithTheRate) {
  // Measured (config/planner/default.yaml swing.spin_overshoot): the robot turns on past the planned touchdown
  // yaw by ~0.10 rad at 4.3 rad/s and ~0.99 rad at 12.9 rad/s; between knots the table is linear.
  const auto cfg = test::config();
  ASSERT_GE(cfg->spin_overshoot.size(), 2u);
  EXPECT_NEAR(spinOvershoot(*cfg, 4.3), 0.10, 1e-12);
  EXPECT_NEAR(spinOvershoot(*cfg, 12.9), 0.99, 1e-12);
  EXPECT_NEAR(spinOvershoot(*cfg, 0.5 * (9.4 + 11.6)), 0.5 * (0.50 + 0.71), 1e-12);
  double last = 0;
  for (double w = 0.0; w <= 14.0; w += 0.05) {
    const double v = spinOvershoot(*cfg, w);
    EXPECT_GE(v, last - 1e-12) << "overshoot must not fall with the rate (w " << w << ")";
    EXPECT_DOUBLE_EQ(spinOvershoot(*cfg, -w), -v);
    last = v;
  }
}

TEST(SpinOvershoot, DecodedSpinsTouchDownShortOfTheTargetInBothDirections) {
  for (const double rotation : {M_PI, -M_PI, 1.5 * M_PI, -1.5 * M_PI}) {
    JumpTask task = defaultTask(JumpFamily::kYawSpin);
    task.rotation = rotation;
    JumpProblem problem(test::robot(), test::config(), task, FitnessMode::kPriority);
    int decoded = 0;
    for (const auto& x : test::randomDesigns(problem, 100, 7)) {
      DecodedPlan p;
      decodeDesign(problem.setup(), x.data(), &p);
      if (!p.ok) continue;
      ++decoded;
      // The touchdown rate turns the way of the target and the aim is short of it, on the target's side of 0.
      ASSERT_GT(p.s3.dtheta * rotation, 0.0) << "rate " << p.s3.dtheta << " for rotation " << rotation;
      const double short_by = spinOvershoot(*test::config(), p.s3.dtheta);
      EXPECT_GT(std::abs(short_by), 0.0);
      EXPECT_NEAR(p.s3.theta, rotation - short_by, 1e-12);
      EXPECT_LT(std::abs(p.s3.theta), std::abs(rotation));
    }
    EXPECT_GT(decoded, 50) << rotation;
  }
}

TEST(SpinOvershoot, ConfigRefusesATableThatIsNotIncreasing) {
  std::string text = test::shippedPlannerConfigText();
  const std::string key = "spin_overshoot: [";
  const auto pos = text.find(key);
  ASSERT_NE(pos, std::string::npos);
  const auto end = text.find("]]", pos);
  ASSERT_NE(end, std::string::npos);
  text.replace(pos, end + 2 - pos, "spin_overshoot: [[4.0, 0.2], [3.0, 0.3], [5.0, 0.1], [6.0]]");
  test::expectPlannerConfigRefused("bad_spin_overshoot.yaml", text,
                                   {"swing.spin_overshoot[1]: rates must increase",
                                    "swing.spin_overshoot[2]: overshoot must not decrease",
                                    "swing.spin_overshoot[3] must be a list of 2 numbers"});
}

}  // namespace
}  // namespace jump::planner
