// The landing shift's per-foot bounds (fsm_states/include/jump_fsm/landing_clearance.h): a foot planned beside
// a ground obstacle is shifted at most to the obstacle's face less the clearance, along the family's axis only.
#include <gtest/gtest.h>

#include <cmath>

#include "jump_fsm/landing_clearance.h"

namespace jump::fsm {
namespace {

// A left jump of 0.24 m straddling a ground obstacle [0.19, 0.23] m along y (the small library's
// left_jump_ground_000): right feet land short of it, left feet beyond it.
JumpTask straddledLeftJump() {
  JumpTask task = defaultTask(JumpFamily::kLeftJump);
  task.distance = 0.24;
  task.num_obstacles = 1;
  task.obstacles[0] = Obstacle{Obstacle::Kind::kGround, 0.19, 0.23, 0.083};
  return task;
}

std::array<Vec3, kNumLegs> feetAround(double y) {
  return {Vec3(0.19, y - 0.12, 0.02), Vec3(0.19, y + 0.12, 0.02), Vec3(-0.19, y - 0.12, 0.02),
          Vec3(-0.19, y + 0.12, 0.02)};
}

TEST(LandingClearance, FeetBesideAGroundObstacleStopAtItsFacesLessTheClearance) {
  const LandingShiftBounds b = landingShiftBounds(straddledLeftJump(), feetAround(0.24), 0.06);
  EXPECT_EQ(b.axis_W, Vec3::UnitY());
  // Right feet at y 0.12: up to 0.19 - 0.06 - 0.12 = 0.01 m toward the obstacle, any distance away from it.
  for (int leg : {kFR, kRR}) {
    EXPECT_NEAR(b.max[leg], 0.01, 1e-12);
    EXPECT_TRUE(std::isinf(b.min[leg]) && b.min[leg] < 0);
  }
  // Left feet at y 0.36: back to 0.23 + 0.06 = 0.29 at most, i.e. -0.07 m.
  for (int leg : {kFL, kRL}) {
    EXPECT_NEAR(b.min[leg], -0.07, 1e-12);
    EXPECT_TRUE(std::isinf(b.max[leg]) && b.max[leg] > 0);
  }
}

TEST(LandingClearance, TheBoundMovesOnlyTheShiftsComponentAlongTheAxis) {
  const LandingShiftBounds b = landingShiftBounds(straddledLeftJump(), feetAround(0.24), 0.06);
  const Vec3 shift(0.03, 0.09, 0.0);  // W: the capture shift of a 1.2 m/s sideways landing
  const Vec3 right = boundedShift(b, kFR, shift), left = boundedShift(b, kFL, shift);
  EXPECT_NEAR(right.x(), 0.03, 1e-12);
  EXPECT_NEAR(right.y(), 0.01, 1e-12);
  EXPECT_EQ(left, shift);
  // Toward the far side the right feet may move freely, the left feet are held at their bound.
  EXPECT_EQ(boundedShift(b, kFR, -shift), -shift);
  EXPECT_NEAR(boundedShift(b, kFL, Vec3(0, -0.2, 0)).y(), -0.07, 1e-12);
}

TEST(LandingClearance, AerialObstaclesAndYawSpinsLeaveTheShiftFree) {
  JumpTask aerial = straddledLeftJump();
  aerial.obstacles[0].kind = Obstacle::Kind::kAerial;
  JumpTask spin = straddledLeftJump();
  spin.family = JumpFamily::kYawSpin;
  for (const JumpTask& task : {aerial, spin}) {
    const LandingShiftBounds b = landingShiftBounds(task, feetAround(0.24), 0.06);
    for (int leg = 0; leg < kNumLegs; ++leg) {
      EXPECT_TRUE(std::isinf(b.min[leg]) && std::isinf(b.max[leg])) << leg;
      EXPECT_EQ(boundedShift(b, leg, Vec3(0.1, 0.2, 0)), Vec3(0.1, 0.2, 0));
    }
  }
}

TEST(LandingClearance, SagittalJumpsBoundAlongX) {
  JumpTask task = defaultTask(JumpFamily::kFrontJump);
  task.num_obstacles = 1;
  task.obstacles[0] = Obstacle{Obstacle::Kind::kGround, 0.244, 0.28, 0.117};
  // Front feet beyond the obstacle (x 0.51), rear feet short of it (x 0.13).
  std::array<Vec3, kNumLegs> feet{Vec3(0.51, -0.1, 0.02), Vec3(0.51, 0.1, 0.02), Vec3(0.13, -0.1, 0.02),
                                  Vec3(0.13, 0.1, 0.02)};
  const LandingShiftBounds b = landingShiftBounds(task, feet, 0.06);
  EXPECT_EQ(b.axis_W, Vec3::UnitX());
  EXPECT_NEAR(b.max[kRR], 0.244 - 0.06 - 0.13, 1e-12);
  EXPECT_NEAR(b.min[kFR], 0.28 + 0.06 - 0.51, 1e-12);
}

}  // namespace
}  // namespace jump::fsm
