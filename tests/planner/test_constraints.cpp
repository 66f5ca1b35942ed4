// Each constraint group detects a crafted violation, and the obstacle check is swept: a point that jumps
// over a thin obstacle between two samples is caught.
#include <gtest/gtest.h>

#include "constraints/constraints.h"
#include "planner_test_support.h"

namespace jump::planner {
namespace {

// A static stand held for 0.1 s (four feet, standing force) as the crafted rollout's starting point.
struct Crafted {
  JumpTask task;
  std::unique_ptr<TaskSetup> setup;
  DecodedPlan plan;
  std::vector<Sample> samples;
  explicit Crafted(JumpTask t = defaultTask(JumpFamily::kFrontJump)) : task(t) {
    setup = std::make_unique<TaskSetup>(test::robot(), *test::config(), task);
    plan.ok = true;
    plan.T1 = plan.d1 = 1.0;
    plan.T2 = 2.0;
    plan.T3 = 3.0;
    PlanarState stand;
    stand.z = setup->stand_z;
    for (int k = 0; k < 3; ++k) {
      Sample s;
      s.t = 0.05 * k;
      s.body = stand;
      for (int leg = 0; leg < kNumLegs; ++leg) {
        s.contact[leg] = 1;
        s.q[leg] = test::robot().standJointAngles(leg);
        s.qd[leg].setZero();
        s.tau[leg].setZero();
        s.force_W[leg] = Vec3(0, 0, setup->mass * setup->gravity / 4);
        setup->geom.compute(leg, s.q[leg], &s.pts[leg]);
      }
      samples.push_back(s);
    }
  }
  AllViolations evaluate() const {
    const auto set = makeAllConstraints();
    return evaluateConstraints(set, ConstraintContext{*setup, plan, samples, 0.0});
  }
};

double groupSum(const AllViolations& v, ConstraintGroup g) {
  double s = 0;
  for (double f : v[static_cast<int>(g)]) s += f;
  return s;
}

TEST(Constraints, StaticStandViolatesNothing) {
  const Crafted c;
  const AllViolations v = c.evaluate();
  for (int g = 0; g < kNumConstraintGroups; ++g)
    EXPECT_EQ(groupSum(v, static_cast<ConstraintGroup>(g)), 0.0) << constraintGroupName(static_cast<ConstraintGroup>(g));
}

TEST(Constraints, ContactForceDetectsPulling) {
  Crafted c;
  c.samples[1].force_W[kRL].z() = -5.0;
  EXPECT_GT(groupSum(c.evaluate(), ConstraintGroup::kContactForce), 0.0);
}

TEST(Constraints, ContactForceDetectsAStep) {
  Crafted c;
  c.samples[2].force_rate = 10 * test::config()->max_force_rate;
  EXPECT_GT(c.evaluate()[static_cast<int>(ConstraintGroup::kContactForce)][1], 0.0);
}

TEST(Constraints, FrictionConeUsesThePlanningMu) {
  Crafted c;
  const double fz = c.samples[1].force_W[kFR].z();
  c.samples[1].force_W[kFR].x() = 0.6 * fz;  // inside the real mu 0.7, outside mu_plan 0.5
  EXPECT_GT(groupSum(c.evaluate(), ConstraintGroup::kFrictionCone), 0.0);
  c.samples[1].force_W[kFR].x() = 0.45 * fz;
  EXPECT_EQ(groupSum(c.evaluate(), ConstraintGroup::kFrictionCone), 0.0);
}

TEST(Constraints, JointAngleSpeedTorqueLimits) {
  Crafted c;
  c.samples[1].q[kRR][kKnee] = 2.9;
  c.samples[1].qd[kFL][kHip] = 39.0;                                   // above 0.9 * 40
  c.samples[1].tau[kRL][kKnee] = 0.85 * test::robot().tau_max[kKnee];  // above 0.8 * 24
  const AllViolations v = c.evaluate();
  EXPECT_GT(v[static_cast<int>(ConstraintGroup::kJointAngle)][kKnee], 0.0);
  EXPECT_GT(v[static_cast<int>(ConstraintGroup::kJointSpeed)][kHip], 0.0);
  EXPECT_GT(v[static_cast<int>(ConstraintGroup::kJointTorque)][kKnee], 0.0);
  EXPECT_EQ(v[static_cast<int>(ConstraintGroup::kJointAngle)][kHip], 0.0);
}

TEST(Constraints, JointHeightDetectsALowKnee) {
  Crafted c;
  c.samples[2].body.z = 0.12;  // crouched so far that the knees touch the ground
  EXPECT_GT(groupSum(c.evaluate(), ConstraintGroup::kJointHeight), 0.0);
}

TEST(Constraints, ValidityDetectsReachAndResidual) {
  Crafted c;
  c.samples[1].reach_excess = 0.02;
  EXPECT_GT(c.evaluate()[static_cast<int>(ConstraintGroup::kValidity)][1], 0.0);
  Crafted d;
  d.plan.residual = 0.1;
  EXPECT_GT(d.evaluate()[static_cast<int>(ConstraintGroup::kValidity)][0], 0.0);
  Crafted s;
  s.samples[1].min_leg_drop = 0.01;  // stance leg along the body: ab/ad singular
  EXPECT_GT(s.evaluate()[static_cast<int>(ConstraintGroup::kValidity)][1], 0.0);
  Crafted e;
  e.samples[1].body.dz = 20.0;
  EXPECT_GT(e.evaluate()[static_cast<int>(ConstraintGroup::kValidity)][2], 0.0);
  // The stand itself is valid.
  Crafted ok;
  const AllViolations all = ok.evaluate();
  for (double f : all[static_cast<int>(ConstraintGroup::kValidity)]) EXPECT_EQ(f, 0.0);
}

TEST(Constraints, ValidityDetectsAbsurdPostures) {
  // A leg bent far past its ab/ad limit (the side-flip basin where the trunk rolled through the floor on legs
  // folded over the back): absurd, not merely a joint-angle violation.
  Crafted a;
  a.samples[1].q[kRL][kAbad] = 3.0;
  EXPECT_GT(a.evaluate()[static_cast<int>(ConstraintGroup::kValidity)][1], 0.0);
  EXPECT_GT(a.evaluate()[static_cast<int>(ConstraintGroup::kJointAngle)][kAbad], 0.0);
  // Just past the limit is a joint-angle violation only.
  Crafted b;
  b.samples[1].q[kRL][kAbad] = test::robot().q_max[kAbad] + 0.1;
  EXPECT_EQ(b.evaluate()[static_cast<int>(ConstraintGroup::kValidity)][1], 0.0);
  EXPECT_GT(b.evaluate()[static_cast<int>(ConstraintGroup::kJointAngle)][kAbad], 0.0);
  // A right leg mirrors the ab/ad limits.
  Crafted r;
  r.samples[1].q[kFR][kAbad] = -3.0;
  EXPECT_GT(r.evaluate()[static_cast<int>(ConstraintGroup::kValidity)][1], 0.0);
  // The CoM inside the ground.
  Crafted g;
  g.samples[1].body.z = 0.02;
  EXPECT_GT(g.evaluate()[static_cast<int>(ConstraintGroup::kValidity)][1], 0.0);
}

TEST(Constraints, ObstacleIsSweptSoNothingTunnels) {
  // A thin wall 1 cm thick, 0.2 m high at x = 1: both samples of the flying body are clear of it, but the
  // feet's path between them crosses it.
  JumpTask t = defaultTask(JumpFamily::kFrontJump);
  t.distance = 2.0;
  t.addObstacle(Obstacle{Obstacle::Kind::kGround, 1.0, 1.01, 0.2});
  Crafted c(t);
  for (Sample& s : c.samples) {
    s.phase = JumpPhase::kFlight;
    s.contact.fill(0);
    s.body.z = 0.45;
  }
  c.samples[1].body.u = 0.6;
  c.samples[2].body.u = 1.4;  // 0.8 m in one step: every tracked point jumps over the wall
  EXPECT_GT(c.evaluate()[static_cast<int>(ConstraintGroup::kObstacle)][0], 0.0);
  // High enough: clear.
  for (Sample& s : c.samples) s.body.z = 0.75;
  EXPECT_EQ(groupSum(c.evaluate(), ConstraintGroup::kObstacle), 0.0);
}

TEST(Constraints, ObstacleCatchesTheTrunkBox) {
  // An aerial obstacle whose lower edge cuts the trunk between its corners' heights.
  JumpTask t = defaultTask(JumpFamily::kFrontJump);
  t.addObstacle(Obstacle{Obstacle::Kind::kAerial, -0.05, 0.05, test::robot().standHeight() + 0.02});
  Crafted c(t);
  EXPECT_GT(c.evaluate()[static_cast<int>(ConstraintGroup::kObstacle)][2], 0.0);
}

}  // namespace
}  // namespace jump::planner

namespace jump::planner {
namespace {

JumpTask frontJumpOverGround(double distance, double start, double end, double height) {
  JumpTask t = defaultTask(JumpFamily::kFrontJump);
  t.distance = distance;
  t.num_obstacles = 1;
  t.obstacles[0].kind = Obstacle::Kind::kGround;
  t.obstacles[0].start = start;
  t.obstacles[0].end = end;
  t.obstacles[0].height = height;
  return t;
}

TEST(StraddleLanding, GroundObstacleBetweenTheFeetAtTheTargetLandsWithTheFeetLessFarAhead) {
  // Small library front_jump_ground_001: 0.318 m, 11.7 cm over [0.244, 0.28]: the front pair lands beyond it,
  // the rear pair short of it. With obstacle_swing.landing_hip_forward (0.45) B touched down 15 cm behind its
  // stand and the front thighs met the obstacle in MuJoCo while it settled; the straddle posture (0.25) lands
  // B nearer the target, every foot still clear of the obstacle.
  const JumpTask task = frontJumpOverGround(0.318, 0.244, 0.28, 0.117);
  const auto cfg = test::config();
  ASSERT_TRUE(cfg->straddle_enabled);
  const TaskSetup straddle(test::robot(), *cfg, task);
  EXPECT_TRUE(straddle.straddle_obstacle);
  EXPECT_FALSE(straddle.over_obstacle);
  PlannerConfig off = *cfg;
  off.straddle_enabled = false;
  const TaskSetup old(test::robot(), off, task);
  EXPECT_FALSE(old.straddle_obstacle);
  const double target = task.targetPosition(test::robot()).x();
  // Hip forward 0.25 instead of 0.45 rad (the shipped config): the feet lead about in that ratio.
  EXPECT_NEAR(straddle.foot_lead,
              old.foot_lead * cfg->straddle_landing_hip_forward / cfg->obstacle_landing_hip_forward, 0.03);
  EXPECT_LT(target - straddle.u3, target - old.u3 - 0.05);             // B touches down nearer the target
  EXPECT_NEAR(straddle.q_land[kFR].y() - old.q_land[kFR].y(), cfg->straddle_landing_hip_forward -
                                                                  cfg->obstacle_landing_hip_forward, 1e-12);
  // At touchdown the front feet are beyond the obstacle and the rear feet short of it (landing posture at u3).
  for (int leg = 0; leg < kNumLegs; ++leg) {
    LegPoints p;
    straddle.geom.compute(leg, straddle.q_land[leg], &p);
    const double foot_x = straddle.u3 + p.foot.x();
    if (frontSign(leg) > 0) EXPECT_GT(foot_x, 0.28 + cfg->obstacle_margin) << leg;
    else EXPECT_LT(foot_x, 0.244 - cfg->obstacle_margin) << leg;
  }
}

TEST(StraddleLanding, OnlyFrontJumpsWithAStraddledGroundObstacle) {
  const auto cfg = test::config();
  // The window's wall lies short of the rear feet at the target: jumped over, not straddled.
  EXPECT_FALSE(TaskSetup(test::robot(), *cfg, frontJumpOverGround(0.8, 0.28, 0.33, 0.3)).straddle_obstacle);
  EXPECT_TRUE(TaskSetup(test::robot(), *cfg, frontJumpOverGround(0.8, 0.28, 0.33, 0.3)).over_obstacle);
  // Beyond the front feet at the target: not straddled.
  EXPECT_FALSE(TaskSetup(test::robot(), *cfg, frontJumpOverGround(0.3, 0.6, 0.65, 0.1)).straddle_obstacle);
  // Rear jumps keep the obstacle posture (their leading pair's knees point the other way).
  JumpTask rear = frontJumpOverGround(-0.318, -0.28, -0.244, 0.117);
  rear.family = JumpFamily::kRearJump;
  EXPECT_FALSE(TaskSetup(test::robot(), *cfg, rear).straddle_obstacle);
  // Flips over ground obstacles keep theirs.
  JumpTask flip = frontJumpOverGround(0.318, 0.244, 0.28, 0.117);
  flip.family = JumpFamily::kFrontFlip;
  flip.rotation = 2 * M_PI;
  EXPECT_FALSE(TaskSetup(test::robot(), *cfg, flip).straddle_obstacle);
}

}  // namespace
}  // namespace jump::planner
