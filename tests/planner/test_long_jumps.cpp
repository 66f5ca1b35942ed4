// The bounds class a plain front jump takes admits the flight its distance needs: a ballistic flight from a
// lift-off the pushing rear legs reach to the touchdown the task sets (docs/planner.md, "Long jumps").
#include <gtest/gtest.h>

#include <cmath>

#include "formulation/jump_model.h"
#include "planner_test_support.h"

namespace jump::planner {
namespace {

constexpr int kGridSteps = 40;

double along(const Bound& b, int i) { return b[0] + (b[1] - b[0]) * i / kGridSteps; }

// Whether a flight with d3, du3 (m/s along the axis) and dz3 (m/s, up positive) within the class's bounds
// lands at the task's touchdown (u3, z3) from a lift-off the rear pair reaches: the CoM at least at its
// standing height (the legs extend at push-off) with the trunk level, and the rear hip pitch joint within the
// leg's longest hip-foot distance (knee at its lower limit) of the rear stand foot. Only the flight is checked
// (no forces, no stance), so a class that fails it cannot hold a feasible design of the task.
bool admitsBallisticFlight(const TaskSetup& s, const DesignBounds& b) {
  const RobotModel& r = s.robot;
  const double l1 = r.thigh_link_length, l2 = r.shank_link_length;
  const double reach = std::sqrt(l1 * l1 + l2 * l2 + 2 * l1 * l2 * std::cos(r.q_min[2]));
  const int rear_leg = 2;  // RR; the rear pair pushes last in a front jump
  const double foot_u = s.foot_W[rear_leg].dot(s.axis_u_W), foot_z = s.foot_W[rear_leg].z();
  const double hip_u = r.hipOffset(rear_leg).dot(s.axis_u_W);  // B is the CoM, trunk level
  const double g = s.gravity;
  for (int i = 0; i <= kGridSteps; ++i) {
    const double d3 = along(b.d[2], i);
    for (int j = 0; j <= kGridSteps; ++j) {
      const double du3 = along(b.touchdown[0], j);
      for (int k = 0; k <= kGridSteps; ++k) {
        const double dz3 = along(b.touchdown[1], k);
        const double u2 = s.u3 - du3 * d3, z2 = s.z3 - dz3 * d3 - 0.5 * g * d3 * d3;
        if (z2 < s.stand_z) continue;
        if (std::hypot(u2 + hip_u - foot_u, z2 - foot_z) <= reach) return true;
      }
    }
  }
  return false;
}

// A plain front jump landing `distance` m ahead, set up with the shipped robot and `cfg`.
TaskSetup frontJumpSetup(const PlannerConfig& cfg, double distance) {
  JumpTask task = defaultTask(JumpFamily::kFrontJump);
  task.distance = distance;
  return TaskSetup(test::robot(), cfg, task);
}

TEST(LongJumps, ThePlainFrontJumpsClassAdmitsTheFlightOf08m) {
  const auto cfg = test::config();
  const TaskSetup s = frontJumpSetup(*cfg, 0.8);
  EXPECT_TRUE(admitsBallisticFlight(s, cfg->boundsFor(JumpFamily::kFrontJump, 0.8, false)))
      << "class " << cfg->boundsName(JumpFamily::kFrontJump, 0.8, false);
}

// No distance up to 0.8 m falls between the classes: each one's class admits its flight.
TEST(LongJumps, EveryPlainFrontJumpUpTo08mTakesAClassAdmittingItsFlight) {
  const auto cfg = test::config();
  for (int cm = 30; cm <= 80; cm += 5) {
    const double distance = cm / 100.0;
    const TaskSetup s = frontJumpSetup(*cfg, distance);
    EXPECT_TRUE(admitsBallisticFlight(s, cfg->boundsFor(JumpFamily::kFrontJump, distance, false)))
        << distance << " m, class " << cfg->boundsName(JumpFamily::kFrontJump, distance, false);
  }
}

// The check has teeth: touchdown bounds of 1.2 m/s forward and 1.5 m/s down (a short jump's) cannot fly
// 0.8 m, nor can a touchdown at rest along the axis.
TEST(LongJumps, TheCheckRefusesTouchdownBoundsTooSlowForTheDistance) {
  const auto cfg = test::config();
  const TaskSetup s = frontJumpSetup(*cfg, 0.8);
  DesignBounds slow = cfg->boundsFor(JumpFamily::kFrontJump, 0.8, false);
  slow.touchdown[0] = {0.0, 1.2};
  slow.touchdown[1] = {-1.5, -0.1};
  EXPECT_FALSE(admitsBallisticFlight(s, slow));
  DesignBounds at_rest = slow;
  at_rest.touchdown[0] = {0.0, 0.0};
  EXPECT_FALSE(admitsBallisticFlight(s, at_rest));
}

}  // namespace
}  // namespace jump::planner
