// Frontal obstacle tasks: the left flip over the 27 cm wall end to end at the default budget (a seed known to
// work: re-measure after formulation changes), and the per-task settings those tasks get (budget factor,
// stance grid; docs/planner.md, "Frontal families").
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "jump/leg_kinematics.h"
#include "jump_planner/plan.h"
#include "jump_planner/presets.h"
#include "formulation/jump_model.h"
#include "planner_test_support.h"

namespace jump::planner {
namespace {

// World (y, z) of a body-frame point for a frontal frame (roll only; the planar model keeps pitch and yaw 0).
Vec2 frontalPoint(const TrajectoryFrame& f, const Vec3& p_B) {
  const double c = std::cos(f.body_rpy.x()), s = std::sin(f.body_rpy.x());
  return Vec2(f.body_pos_W.y() + c * p_B.y() - s * p_B.z(), f.body_pos_W.z() + s * p_B.y() + c * p_B.z());
}

// How far (m) a point lies inside the wall [y0, y1] x [0, h] grown by m; < 0 outside.
double insideWall(const Vec2& p, double y0, double y1, double h, double m) {
  return std::min({p.x() - (y0 - m), (y1 + m) - p.x(), (h + m) - p.y()});
}

TEST(ShowcasePlans, LeftFlipOverWallIsFeasible) {
  const JumpTask task = *presetTask("left_flip_over_27cm");
  ASSERT_EQ(task.num_obstacles, 1);
  const Obstacle& wall = task.obstacles[0];
  EXPECT_NEAR(wall.height, 0.27, 1e-12);
  // Seeds 1-5 are feasible at the default (2x) obstacle budget (2 and 5 through the final-check fallback; seed 3's
  // best passes the 1 ms check itself; docs/planner.md); a seed's DE run changes
  // with any rounding-level change of the fitness: re-measure after formulation or speed changes.
  PlanOptions o;
  o.solver = test::config()->default_solver;
  o.seed = 3;
  o.threads = 2;
  o.fitness_mode = test::config()->mode;
  const PlanResult r = planJump(test::robot(), test::config(), task, o);
  ASSERT_TRUE(r.feasible) << (r.violated.empty() ? "" : r.violated[0]);
  EXPECT_LT(r.landing_position_error_m, 0.01);
  EXPECT_LT(r.landing_orientation_error_rad, M_PI / 180);
  const Trajectory& t = r.trajectory;
  ASSERT_GT(t.frames.size(), 50u);
  EXPECT_NEAR(t.frames.back().body_rpy.x(), -2 * M_PI, 1e-6);  // a full left roll

  // Every frame: hips, knees, the thigh and shank segments and the flight feet of all four legs and the trunk's
  // corners stay out of the wall grown by the planner's margin (1 mm of slack: the frames interpolate the 1 ms
  // check's samples); the right legs lift first (paper V).
  const RobotModel& robot = test::robot();
  const LegKinematics kin(robot);
  const double m = test::config()->obstacle_margin - 1e-3;
  double worst = -1;
  bool cleared_top = false;
  for (const auto& f : t.frames) {
    EXPECT_FALSE(f.contact[kFL] == 0 && f.contact[kFR] == 1) << "left legs lifted before the right ones at t " << f.t;
    for (int leg = 0; leg < kNumLegs; ++leg) {
      LegPoints p;
      kin.compute(leg, Vec3(f.q[leg * 3], f.q[leg * 3 + 1], f.q[leg * 3 + 2]), &p);
      const bool stance = f.contact[leg] != 0;
      for (int k = 0; k <= 10; ++k) {
        const double a = k / 10.0;
        worst = std::max(worst, insideWall(frontalPoint(f, p.hip + a * (p.knee - p.hip)), wall.start, wall.end, wall.height, m));
        if (!stance)
          worst = std::max(worst, insideWall(frontalPoint(f, p.knee + a * (p.foot - p.knee)), wall.start, wall.end, wall.height, m));
      }
      // Over the wall (between its faces) the lowest point of the leg is above it.
      const Vec2 foot = frontalPoint(f, p.foot);
      if (!stance && foot.x() > wall.start && foot.x() < wall.end && foot.y() > wall.height) cleared_top = true;
    }
    for (double sy : {-1.0, 1.0})
      for (double sz : {-1.0, 1.0})
        worst = std::max(worst, insideWall(frontalPoint(f, Vec3(0, sy * 0.5 * robot.trunk_size.y(), sz * 0.5 * robot.trunk_size.z())),
                                           wall.start, wall.end, wall.height, m));
  }
  EXPECT_LT(worst, 0.0) << "a leg or the trunk enters the wall's margin by " << worst << " m";
  EXPECT_TRUE(cleared_top) << "no foot passed above the wall";

  // At touchdown every foot is beyond the wall's far face plus margin, on the ground.
  const TrajectoryFrame& td = t.frames.back();
  for (int leg = 0; leg < kNumLegs; ++leg) {
    const Vec2 foot = frontalPoint(td, kin.footInBody(leg, Vec3(td.q[leg * 3], td.q[leg * 3 + 1], td.q[leg * 3 + 2])));
    EXPECT_GT(foot.x(), wall.end + test::config()->obstacle_margin) << "leg " << leg;
    EXPECT_LT(foot.y(), robot.foot_radius + 0.01) << "leg " << leg;
  }
}

TEST(FrontalObstacleTasks, GetTheObstacleBudgetAndTheFinerStanceGrid) {
  const PlannerConfig& cfg = *test::config();
  const JumpTask flip = *presetTask("left_flip_over_27cm");
  EXPECT_EQ(defaultBudget(cfg, flip), std::lround(cfg.budget * cfg.obstacle_budget_factor));
  EXPECT_EQ(defaultBudget(cfg, defaultTask(JumpFamily::kLeftFlip)), cfg.budget);
  EXPECT_DOUBLE_EQ(TaskSetup(test::robot(), cfg, flip).stance_dt, cfg.frontal_obstacle_stance_dt);
  EXPECT_DOUBLE_EQ(TaskSetup(test::robot(), cfg, defaultTask(JumpFamily::kLeftFlip)).stance_dt, cfg.stance_dt);
  JumpTask jump = defaultTask(JumpFamily::kLeftJump);
  jump.addObstacle(Obstacle{Obstacle::Kind::kGround, 0.20, 0.24, 0.15});
  EXPECT_DOUBLE_EQ(TaskSetup(test::robot(), cfg, jump).stance_dt, cfg.frontal_obstacle_stance_dt);
  // Sagittal obstacle tasks keep the configured grid.
  EXPECT_DOUBLE_EQ(TaskSetup(test::robot(), cfg, *presetTask("desk_27cm")).stance_dt, cfg.stance_dt);
}

}  // namespace
}  // namespace jump::planner
