// The push's trunk feedback (fsm_states/include/jump_fsm/stance_feedback.h): the wrench the gains ask for, and
// its share among the planted feet.
#include <gtest/gtest.h>

#include "jump_fsm/stance_feedback.h"

namespace jump::fsm {
namespace {

// Feet of a stand around B (W, level trunk): FR, FL, RR, RL.
std::array<Vec3, kNumLegs> standFeet() {
  return {Vec3(0.19, -0.11, -0.3), Vec3(0.19, 0.11, -0.3), Vec3(-0.19, -0.11, -0.3), Vec3(-0.19, 0.11, -0.3)};
}

struct Wrench {
  Vec3 force = Vec3::Zero(), moment = Vec3::Zero();
};
Wrench wrenchOf(const std::array<Vec3, kNumLegs>& feet, const std::array<Vec3, kNumLegs>& f) {
  Wrench w;
  for (int leg = 0; leg < kNumLegs; ++leg) {
    w.force += f[leg];
    w.moment += feet[leg].cross(f[leg]);
  }
  return w;
}

TEST(StanceFeedback, TheWrenchIsMassAndInertiaTimesTheGainsOnTheErrors) {
  StanceFeedbackGains g;
  g.position = 50;
  g.velocity = 10;
  g.attitude = 100;
  g.rate = 20;
  TrunkError e;
  e.position_W = Vec3(0.01, 0, 0);
  e.velocity_W = Vec3(0, -0.1, 0.2);
  e.rotation_W = Vec3(0, 0.02, 0);
  e.omega_W = Vec3(0.5, 0, 0);
  const Mat3 I = Vec3(0.1, 0.26, 0.33).asDiagonal();
  Vec3 F, M;
  stanceWrench(g, e, 10.4, I, &F, &M);
  EXPECT_TRUE(F.isApprox(10.4 * Vec3(0.5, -1.0, 2.0), 1e-12));
  EXPECT_TRUE(M.isApprox(Vec3(0.1 * 10, 0.26 * 2, 0), 1e-12));
  EXPECT_FALSE(StanceFeedbackGains{}.enabled());
  EXPECT_TRUE(g.enabled());
}

TEST(StanceFeedback, FourFeetMakeAnyWrenchExactly) {
  const auto feet = standFeet();
  const std::array<bool, kNumLegs> planted{true, true, true, true};
  std::array<Vec3, kNumLegs> f;
  const Vec3 F(5, -8, 20), M(1.5, -2.0, 0.8);
  EXPECT_EQ(distributeWrench(planted, feet, F, M, 1e3, &f), 4);
  const Wrench w = wrenchOf(feet, f);
  EXPECT_NEAR((w.force - F).norm(), 0, 0.01);  // N: the damping shrinks it by 1e-4
  EXPECT_NEAR((w.moment - M).norm(), 0, 0.01);
}

TEST(StanceFeedback, APairOnALineTradesTheMomentAboutItForNothingElse) {
  // The rear pair (a line along y): a pitch moment about that line cannot come from forces at it, only with a
  // force; asked for force and roll, the pair makes them, and the feet in the air get nothing.
  const auto feet = standFeet();
  const std::array<bool, kNumLegs> planted{false, false, true, true};
  std::array<Vec3, kNumLegs> f;
  const Vec3 F(10, 0, 30), r_line = feet[2];
  const Vec3 M(2.0, r_line.cross(F).y(), 0);  // the pitch moment that force makes about the line
  EXPECT_EQ(distributeWrench(planted, feet, F, M, 1e3, &f), 2);
  EXPECT_TRUE(f[0].isZero() && f[1].isZero());
  const Wrench w = wrenchOf(feet, f);
  EXPECT_NEAR((w.force - F).norm(), 0, 0.01);  // N: the damping shrinks it by 1e-4
  EXPECT_NEAR((w.moment - M).norm(), 0, 0.01);
  // Asked for pitch alone, the pair can only trade: whatever it makes, the pitch about its line is r x F.
  distributeWrench(planted, feet, Vec3::Zero(), Vec3(0, 3.0, 0), 1e3, &f);
  const Wrench p = wrenchOf(feet, f);
  EXPECT_NEAR(p.moment.y(), r_line.cross(p.force).y(), 1e-6);
  EXPECT_GT(p.force.norm(), 1.0);  // the pitch it makes comes with a force
}

TEST(StanceFeedback, EachFootIsBoundedAndNothingIsPlantedGivesNothing) {
  const auto feet = standFeet();
  std::array<Vec3, kNumLegs> f;
  EXPECT_EQ(distributeWrench({true, true, true, true}, feet, Vec3(0, 0, 400), Vec3::Zero(), 40, &f), 4);
  for (const Vec3& fk : f) EXPECT_LE(fk.norm(), 40 + 1e-9);
  EXPECT_EQ(distributeWrench({false, false, false, false}, feet, Vec3(0, 0, 400), Vec3::Zero(), 40, &f), 0);
  for (const Vec3& fk : f) EXPECT_TRUE(fk.isZero());
}

}  // namespace
}  // namespace jump::fsm
