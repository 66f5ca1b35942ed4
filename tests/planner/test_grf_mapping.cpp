// The design vector's closed-form GRF polynomials reproduce the phase boundary states; forces are
// continuous (standing force at t = 0, zero on a pair when it lifts); the RK4 re-simulation of the SRB
// equations with the planned GRFs reaches the planned touchdown pose.
#include <gtest/gtest.h>

#include "plan_outputs.h"
#include "planner_test_support.h"

namespace jump::planner {
namespace {

class GrfMapping : public testing::TestWithParam<JumpFamily> {};

TEST_P(GrfMapping, PhasePolynomialsReachTheBoundaryStates) {
  const JumpTask task = defaultTask(GetParam());
  JumpProblem problem(test::robot(), test::config(), task, FitnessMode::kPriority);
  const TaskSetup& su = problem.setup();
  int decoded = 0;
  for (const auto& x : test::randomDesigns(problem, 200, 1)) {
    DecodedPlan p;
    decodeDesign(su, x.data(), &p);
    if (!p.ok || p.residual > 1e-6) continue;
    ++decoded;
    auto near = [](const PlanarState& a, const PlanarState& b, double tol) {
      return std::abs(a.u - b.u) < tol && std::abs(a.z - b.z) < tol && std::abs(a.theta - b.theta) < tol &&
             std::abs(a.du - b.du) < tol && std::abs(a.dz - b.dz) < tol && std::abs(a.dtheta - b.dtheta) < tol;
    };
    const PlanarState e1{p.p1u.pos(p.d1), p.p1z.pos(p.d1), p.p1th.pos(p.d1),
                         p.p1u.vel(p.d1), p.p1z.vel(p.d1), p.p1th.vel(p.d1)};
    EXPECT_TRUE(near(e1, p.s1, 1e-9));
    const PlanarState e2{p.p2u.pos(p.d2), p.p2z.pos(p.d2), p.p2th.pos(p.d2),
                         p.p2u.vel(p.d2), p.p2z.vel(p.d2), p.p2th.vel(p.d2)};
    EXPECT_TRUE(near(e2, p.s2, 1e-6));
    // Phase 2 starts where phase 1 ends (states and net force).
    EXPECT_NEAR(p.p2z.accel(0), p.p1z.accel(p.d1), 1e-6);
    EXPECT_NEAR(p.p2u.accel(0), p.p1u.accel(p.d1), 1e-6);
    // Samples: the standing force at t = 0, zero force at take-off, the touchdown pose at T3.
    std::vector<Sample> s;
    rollout(su, p, {0.0, p.T1, p.T2, p.T3}, &s);
    double fz = 0;
    for (int leg = 0; leg < kNumLegs; ++leg) fz += s[0].force_W[leg].z();
    EXPECT_NEAR(fz, su.mass * su.gravity, 1e-6);
    for (int leg = 0; leg < kNumLegs; ++leg) EXPECT_LT(s[2].force_W[leg].norm(), 1e-4);
    if (su.planar()) {
      const int lift_partner = su.lift_leg == kFR ? (su.kind == ModelKind::kSagittal ? kFL : kRR) : -1;
      EXPECT_LT(s[1].force_W[su.lift_leg].norm(), 1e-4);
      if (lift_partner >= 0) {
        EXPECT_LT(s[1].force_W[lift_partner].norm(), 1e-4);
      }
    }
    EXPECT_NEAR(s[3].body.u, su.u3, 1e-9);
    EXPECT_NEAR(s[3].body.z, su.z3, 1e-9);
    EXPECT_NEAR(s[3].body.theta, su.theta3, 1e-9);
  }
  EXPECT_GT(decoded, 100) << "most random designs decode";
}

TEST_P(GrfMapping, Rk4ResimulationReachesThePlannedTouchdown) {
  const JumpTask task = defaultTask(GetParam());
  JumpProblem problem(test::robot(), test::config(), task, FitnessMode::kPriority);
  int checked = 0;
  for (const auto& x : test::randomDesigns(problem, 150, 2)) {
    DecodedPlan p;
    decodeDesign(problem.setup(), x.data(), &p, 48);
    if (!p.ok || p.residual > 1e-6) continue;
    // Only physically plausible pushes (random designs can ask for tens of kN): what a plan can be.
    std::vector<Sample> s;
    rollout(problem.setup(), p, sampleTimes(p, 0.005, 0.005), &s);
    double fmax = 0, wmax = 0;
    for (const Sample& o : s) {
      wmax = std::max(wmax, std::abs(o.body.dtheta));
      for (const Vec3& f : o.force_W) fmax = std::max(fmax, f.norm());
    }
    if (fmax > 2000 || wmax > 40) continue;
    const Resimulation r = resimulate(problem.setup(), p);
    EXPECT_LT(r.landing_position_error_m, 0.01);
    EXPECT_LT(r.landing_orientation_error_rad, 1.0 * M_PI / 180);
    EXPECT_LT(r.max_position_error_m, 0.005);
    ++checked;
  }
  EXPECT_GE(checked, 1);
}

INSTANTIATE_TEST_SUITE_P(Families, GrfMapping,
                         testing::Values(JumpFamily::kFrontJump, JumpFamily::kBackFlip, JumpFamily::kLeftFlip,
                                         JumpFamily::kRightJump, JumpFamily::kYawSpin),
                         [](const auto& info) { return std::string(familyName(info.param)); });

}  // namespace
}  // namespace jump::planner
