// The design vector's closed-form GRF polynomials reproduce the phase boundary states; forces are
// continuous (standing force at t = 0, zero on a pair when it lifts); the RK4 re-simulation of the SRB
// equations with the planned GRFs reaches the planned touchdown pose.
#include <cmath>
#include <gtest/gtest.h>

#include "formulation/plan_outputs.h"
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
    EXPECT_NEAR(s[3].body.theta, p.s3.theta, 1e-9);
    // The touchdown rotation is the target's; a yaw spin's is short of it by the spin the feet absorb.
    const double absorbed = su.planar() ? 0.0 : spinOvershoot(*su.config, p.s3.dtheta);
    EXPECT_NEAR(p.s3.theta, su.theta3 - absorbed, 1e-12);
  }
  EXPECT_GT(decoded, 100) << "most random designs decode";
}

TEST_P(GrfMapping, Rk4ResimulationReachesThePlannedTouchdown) {
  const JumpTask task = defaultTask(GetParam());
  JumpProblem problem(test::robot(), test::config(), task, FitnessMode::kPriority);
  int checked = 0;
  for (const auto& x : test::randomDesigns(problem, 400, 2)) {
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

// The plan's whole-robot CoM offset from B in W at phase-2 time tau.
Vec3 o_W(const TaskSetup& su, const DecodedPlan& p, double tau) {
  return p.p2_ou(tau) * su.axis_u_W + Vec3(0, 0, p.p2_oz(tau));
}

TEST(StanceRotation, FrontalStanceUsesThePlantedFeetInertia) {
  // Planted legs do not roll with the trunk: with Table I's Ixx (0.070, mostly legs) the stance GRFs carried
  // ~1.4x the angular momentum of the planned joint motion and side flips over-rotated in MuJoCo.
  JumpProblem flip(test::robot(), test::config(), defaultTask(JumpFamily::kLeftFlip), FitnessMode::kPriority);
  const TaskSetup& su = flip.setup();
  EXPECT_NEAR(su.inertia, test::robot().body_inertia_B.x(), 1e-12);
  EXPECT_GT(su.stance_inertia[0], 0.01);
  EXPECT_LT(su.stance_inertia[0], su.stance_inertia[1]);  // four feet planted hold the legs back more
  EXPECT_LT(su.stance_inertia[1], 0.8 * su.inertia);
  // Sagittal stances keep Table I's pitch inertia (effective within a few % along plans).
  JumpProblem back(test::robot(), test::config(), defaultTask(JumpFamily::kBackFlip), FitnessMode::kPriority);
  EXPECT_EQ(back.setup().stance_inertia[0], back.setup().inertia);
  EXPECT_EQ(back.setup().stance_inertia[1], back.setup().inertia);
  // The GRFs' angular impulse over both stance phases equals the flight's angular momentum (= the momentum of
  // the planned joint motion at take-off), so force tracking and joint tracking agree on the flight rotation.
  int checked = 0;
  for (const auto& x : test::randomDesigns(flip, 1000, 3)) {
    DecodedPlan p;
    decodeDesign(su, x.data(), &p, 48);
    if (!p.ok || p.residual > 1e-6) continue;
    const double dw = p.s2.dtheta - p.s1.dtheta;
    const double exact = (p.flight_L - su.stance_inertia[0] * p.s1.dtheta) / dw;
    if (std::abs(dw) < 2.0 || exact < 0.7 * su.stance_inertia[1] || exact > 1.4 * su.stance_inertia[1]) continue;
    // Angular impulse of the planned GRFs about the CoM on a fine grid through T1 and T2.
    std::vector<double> times;
    const int n = 1000;
    for (int k = 0; k <= n; ++k) times.push_back(p.T1 * k / n);
    for (int k = 1; k <= n; ++k) times.push_back(p.T1 + p.d2 * k / n);
    std::vector<Sample> s;
    rollout(su, p, times, &s);
    auto moment = [&](const Sample& o) {
      double m = 0;
      const Vec3 c = bodyPosition(su, o.body);
      for (int leg = 0; leg < kNumLegs; ++leg) m += (su.foot_W[leg] - c).cross(o.force_W[leg]).dot(su.normal_W);
      return m;
    };
    double fmax = 0;
    for (const Sample& o : s)
      for (const Vec3& f : o.force_W) fmax = std::max(fmax, f.norm());
    if (fmax > 1000) continue;  // only physically plausible pushes (random designs ask for kN)
    // Simpson per phase (samples 0..n in phase 1, n..2n in phase 2).
    double impulse = 0;
    for (int ph = 0; ph < 2; ++ph) {
      const double h = (ph == 0 ? p.T1 : p.d2) / n;
      double sum = moment(s[ph * n]) + moment(s[ph * n + n]);
      for (int k = 1; k < n; ++k) sum += (k % 2 ? 4.0 : 2.0) * moment(s[ph * n + k]);
      impulse += sum * h / 3.0;
    }
    EXPECT_NEAR(impulse, p.flight_L, 1e-3 * std::abs(p.flight_L) + 1e-4);
    // The flight momentum is the composite model's at take-off: I(q2) theta2' + h(q2, qd2).
    std::array<Vec3, kNumLegs> q{}, qd{};
    for (int leg = 0; leg < kNumLegs; ++leg) p.swing[leg].eval(p.T2, &q[leg], &qd[leg]);
    double I2, h2;
    compositeAboutNormal(su, q, qd, &I2, &h2);
    EXPECT_NEAR(I2 * p.s2.dtheta + h2, p.flight_L, 1e-6 * std::abs(p.flight_L) + 1e-9);
    ++checked;
  }
  EXPECT_GE(checked, 5);
}

TEST(StanceRotation, SagittalFlipPhaseTwoTurnsAsTheMultibody) {
  // With the pushing pair planted the trunk pivots freely about its feet: the multibody robot tracking the
  // planned joints turns with its effective inertia (composite + planted legs' counter-rotation, below Table I's
  // 0.26) under the GRF moment about the whole-robot CoM. With Table I the MuJoCo trunk pitched ~14 % ahead of
  // the plan and the tilted GRFs lost forward impulse (back flips landed 8-13 cm short).
  auto multibody = std::make_shared<PlannerConfig>(*test::config());
  multibody->multibody_stance2[static_cast<int>(JumpFamily::kFrontFlip)] = true;  // shipped for back flips only (docs/results.md)
  for (const JumpFamily fam : {JumpFamily::kBackFlip, JumpFamily::kFrontFlip}) {
    SCOPED_TRACE(familyName(fam));
    JumpProblem flip(test::robot(), multibody, defaultTask(fam), FitnessMode::kPriority);
    const TaskSetup& su = flip.setup();
    ASSERT_TRUE(su.multibody_stance2);
    int checked = 0;
    double mean_inertia = 0, o_error = 0, o_size = 0;
    for (const auto& x : test::randomDesigns(flip, 2000, 5)) {
      DecodedPlan p;
      decodeDesign(su, x.data(), &p, 48);
      if (!p.ok || p.residual > 1e-6) continue;
      ASSERT_TRUE(p.p2_multibody);
      // Phase 2: stance_inertia2 theta'' equals the rollout GRFs' moment about B + o (the composite CoM
      // measured on the planned posture) at every sample.
      std::vector<double> times;
      for (int k = 0; k <= 20; ++k) times.push_back(p.T1 + p.d2 * (0.02 + 0.96 * k / 20.0));
      std::vector<Sample> s;
      rollout(su, p, times, &s);
      double fmax = 0;
      bool in_reach = true;
      for (const Sample& o : s) {
        in_reach = in_reach && o.reach_excess <= 0;
        for (const Vec3& f : o.force_W) fmax = std::max(fmax, f.norm());
      }
      if (fmax > 1000 || !in_reach) continue;  // only physically plausible pushes (random designs ask for kN)
      EXPECT_GT(p.stance_inertia2, 0.15);
      EXPECT_LT(p.stance_inertia2, 1.1 * su.inertia);
      mean_inertia += p.stance_inertia2;
      for (const Sample& o : s) {
        const double tau = o.t - p.T1;
        const Vec3 c = bodyPosition(su, o.body) + o_W(su, p, tau);
        double m = 0;
        for (int leg = 0; leg < kNumLegs; ++leg) m += (su.foot_W[leg] - c).cross(o.force_W[leg]).dot(su.normal_W);
        EXPECT_NEAR(m, p.stance_inertia2 * p.p2th.accel(tau), 1e-6 * (1.0 + fmax));
        std::array<Vec3, kNumLegs> q{}, qd{};
        for (int leg = 0; leg < kNumLegs; ++leg) q[leg] = o.q[leg];
        double I, h;
        Vec3 com_B;
        compositeAboutNormal(su, q, qd, &I, &h, nullptr, nullptr, &com_B);
        o_error += (su.rotation(o.body.theta) * com_B - o_W(su, p, tau)).norm();
        o_size += o_W(su, p, tau).norm();
      }
      ++checked;
    }
    EXPECT_GE(checked, 5);
    EXPECT_LT(mean_inertia / std::max(1, checked), 0.95 * su.inertia);  // the planted legs counter-rotate
    // o is fitted on the previous pass's motion: close to the final one's on average (random designs).
    EXPECT_GT(o_size, 0.0);
    EXPECT_LT(o_error, 0.6 * o_size);
  }
  // Jumps keep the rigid body about B, so do front flips as shipped; rigid_body restores Table I for back flips.
  JumpProblem jump(test::robot(), test::config(), defaultTask(JumpFamily::kFrontJump), FitnessMode::kPriority);
  EXPECT_FALSE(jump.setup().multibody_stance2);
  EXPECT_TRUE(JumpProblem(test::robot(), test::config(), defaultTask(JumpFamily::kBackFlip), FitnessMode::kPriority)
                  .setup()
                  .multibody_stance2);
  EXPECT_FALSE(JumpProblem(test::robot(), test::config(), defaultTask(JumpFamily::kFrontFlip), FitnessMode::kPriority)
                   .setup()
                   .multibody_stance2);
  auto rigid = std::make_shared<PlannerConfig>(*test::config());
  rigid->multibody_stance2[static_cast<int>(JumpFamily::kBackFlip)] = false;
  // Any sagittal family may take the multibody phase 2 (front jumps: the desk lands with it); frontal ones never.
  auto mb_jumps = std::make_shared<PlannerConfig>(*test::config());
  for (const JumpFamily f : {JumpFamily::kFrontJump, JumpFamily::kRearJump, JumpFamily::kLeftFlip})
    mb_jumps->multibody_stance2[static_cast<int>(f)] = true;
  EXPECT_TRUE(JumpProblem(test::robot(), mb_jumps, defaultTask(JumpFamily::kFrontJump), FitnessMode::kPriority)
                  .setup()
                  .multibody_stance2);
  EXPECT_TRUE(JumpProblem(test::robot(), mb_jumps, defaultTask(JumpFamily::kRearJump), FitnessMode::kPriority)
                  .setup()
                  .multibody_stance2);
  EXPECT_FALSE(JumpProblem(test::robot(), mb_jumps, defaultTask(JumpFamily::kLeftFlip), FitnessMode::kPriority)
                   .setup()
                   .multibody_stance2);
  JumpProblem back(test::robot(), rigid, defaultTask(JumpFamily::kBackFlip), FitnessMode::kPriority);
  EXPECT_FALSE(back.setup().multibody_stance2);
  for (const auto& x : test::randomDesigns(back, 20, 5)) {
    DecodedPlan p;
    decodeDesign(back.setup(), x.data(), &p, 48);
    EXPECT_FALSE(p.p2_multibody);
    EXPECT_EQ(p.stance_inertia2, back.setup().inertia);
  }
}

INSTANTIATE_TEST_SUITE_P(Families, GrfMapping,
                         testing::Values(JumpFamily::kFrontJump, JumpFamily::kBackFlip, JumpFamily::kLeftFlip,
                                         JumpFamily::kRightJump, JumpFamily::kYawSpin),
                         [](const auto& info) { return std::string(familyName(info.param)); });

}  // namespace
}  // namespace jump::planner
