// Phase 2 [T1, T2], the pushing pair (docs/formulation.md, "Closed form" and "Stance rotation"): the
// translational conditions give a cubic force per axis; the two angular conditions fix the null shape's
// amplitudes through a 2x2 linear system; frontal tasks calibrate the stance inertia to the flight's momentum,
// and the multibody pass solves the phase again about the whole-robot CoM.
#include <Eigen/Dense>
#include <algorithm>
#include <cmath>

#include "formulation/decoder_stages.h"

namespace jump::planner::decoder {
namespace {

// Frontal calibration: phase 2 fully calibrated from this added rate on (rad/s), blended below it; the
// calibrated inertia kept within [min, max] times the planted-feet value.
constexpr double kCalibrationFullRate = 2.0;
constexpr double kCalibratedInertiaMin = 0.7, kCalibratedInertiaMax = 1.4;
// The 2x2 system is singular when |det| <= this times its largest entry squared.
constexpr double kSingularDeterminant = 1e-14;
// Multibody pass: Chebyshev-spaced nodes over the phase, passes, and the effective inertia's clamp (times the
// planted-feet value).
constexpr int kMultibodyNodes = 9;
constexpr int kMultibodyPasses = 2;
constexpr double kEffectiveInertiaMin = 0.5, kEffectiveInertiaMax = 1.5;
constexpr double kPi = 3.14159265358979323846;

// The rotation law I theta'' = M with M the GRF moment about B + o(tau) (o = 0: the rigid body about B), and
// the phase's translational forces and CoM motion it is solved along.
struct Phase2Rotation {
  const TaskSetup& setup;
  DecodedPlan& P;
  Poly fu, fz, phi, Phi, cu, cz, minus_g;
  Vec2 p;  // the pushing foot in the plane
  // Set by prepare(), the same for every solve: the foot from the particular CoM (p - c), Phi fz, -(Phi fu).
  Poly foot_u, foot_z, Phi_fz, minus_Phi_fu;

  void prepare() {
    foot_u = Poly::constant(p.x()) - cu;
    foot_z = Poly::constant(p.y()) - cz;
    Phi_fz = Phi * fz;
    minus_Phi_fu = -1.0 * (Phi * fu);
  }

  // Solves for the shape amplitudes alpha and sets P.p2u, p2z, p2th; false if the system is singular.
  bool solve(double I, const Poly& ou, const Poly& oz) const {
    const PlanarState &s1 = P.s1, &s2 = P.s2;
    const Poly ru = foot_u - ou, rz = foot_z - oz;
    const double k = setup.kappa * setup.mass / I;
    const Poly G0 = k * (rz * fu - ru * fz);
    const Poly Gu = k * (rz * phi + Phi_fz);
    const Poly Gz = k * (minus_Phi_fu - ru * phi);
    // int_0^d G and int_0^d (d - tau) G = (double integral)(d).
    const Poly iG0 = integrate(G0), iGu = integrate(Gu), iGz = integrate(Gz);
    Eigen::Matrix2d A;
    A << iGu(P.d2), iGz(P.d2), integrate(iGu)(P.d2), integrate(iGz)(P.d2);
    const Eigen::Vector2d b(s2.dtheta - s1.dtheta - iG0(P.d2),
                            s2.theta - s1.theta - s1.dtheta * P.d2 - integrate(iG0)(P.d2));
    const double det = A.determinant();
    const double scale = A.cwiseAbs().maxCoeff();
    const bool ok = std::abs(det) > kSingularDeterminant * scale * scale && std::isfinite(det);
    const Eigen::Vector2d alpha = ok ? Eigen::Vector2d(A.inverse() * b) : Eigen::Vector2d(0, 0);
    P.p2u = motion(s1.u, s1.du, fu + alpha[0] * phi);
    P.p2z = motion(s1.z, s1.dz, fz + alpha[1] * phi + minus_g);
    P.p2th = motion(s1.theta, s1.dtheta, G0 + alpha[0] * Gu + alpha[1] * Gz);
    return ok;
  }
};

// Effective stance inertia (frontal): the phase-2 inertia is calibrated so that the GRFs' angular impulse over
// both stance phases equals the flight's angular momentum, i.e. the momentum of the planned joint motion at
// take-off (docs/formulation.md, "stance rotation"); blended to the planted-feet value when the phase adds
// little rotation (jumps), and kept within [kCalibratedInertiaMin, kCalibratedInertiaMax] times it.
void calibrateStanceInertia(const TaskSetup& setup, DecodedPlan* plan) {
  DecodedPlan& P = *plan;
  const double Is1 = setup.stance_inertia[0], Is2 = setup.stance_inertia[1];
  const double dw = P.s2.dtheta - P.s1.dtheta;
  const double w = std::min(1.0, std::abs(dw) / kCalibrationFullRate);
  if (w > 0) {
    const double exact = (P.flight_L - Is1 * P.s1.dtheta) / dw;
    const double calibrated = std::min(kCalibratedInertiaMax * Is2,
                                       std::max(kCalibratedInertiaMin * Is2, std::isfinite(exact) ? exact : Is2));
    P.stance_inertia2 = w * calibrated + (1.0 - w) * Is2;
  }
}

// The multibody pass's nodes: phase fractions (Chebyshev-spaced) and the QR factorisation of the cubic's
// least-squares matrix over them, the same for every design.
struct MultibodyNodes {
  std::array<double, kMultibodyNodes> s{};
  Eigen::ColPivHouseholderQR<Eigen::Matrix<double, kMultibodyNodes, 4>> cubic_fit;
};

const MultibodyNodes& multibodyNodes() {
  static const MultibodyNodes nodes = [] {
    MultibodyNodes n;
    Eigen::Matrix<double, kMultibodyNodes, 4> Ao;
    for (int j = 0; j < kMultibodyNodes; ++j) {
      // libm's cosine at run time, not the compiler's constant folding (correctly rounded; libm need not be).
      volatile double angle = kPi * j / (kMultibodyNodes - 1);
      const double sn = 0.5 * (1.0 - std::cos(angle));
      n.s[j] = sn;
      Ao.row(j) << 1.0, sn, sn * sn, sn * sn * sn;
    }
    n.cubic_fit = Ao.colPivHouseholderQr();
    return n;
  }();
  return nodes;
}

// The lifting leg's terms at the nodes: its swing (fixed through phase 2) at the same times in every pass.
struct LiftTermsAtNodes {
  std::array<bool, kMultibodyNodes> known{};
  std::array<LegInertiaTerms, kMultibodyNodes> terms;
};

// The lifting leg's terms at node j (at the time tau after T1, joint speed zero as the planted leg's h_w): the
// cached tuck when it rests there, else computed once per node.
const LegInertiaTerms* liftTermsAt(const TaskSetup& setup, const DecodedPlan& P, int j, double tau,
                                   LiftTermsAtNodes* memo) {
  if (memo->known[j]) return &memo->terms[j];
  const int lift = setup.lift_leg;
  Vec3 q, qd;
  const SwingSegment seg = P.swing[lift].eval(P.T1 + tau, &q, &qd);
  if (seg == SwingSegment::kTucked && P.rest.has_tucked && q == P.rest.q_tucked[lift])
    return &P.rest.tucked_terms[lift];
  const Vec3 at_rest = Vec3::Zero();
  LegPoints pts;
  setup.geom.compute(lift, q, &pts, &at_rest);
  legInertiaTerms(setup, lift, pts, at_rest, &memo->terms[j]);
  memo->known[j] = true;
  return &memo->terms[j];
}

// One node j of the multibody pass: the effective inertia I(q) + h_w and the composite CoM's offset o from B in
// the plane, along the motion last solved.
void multibodyNode(const TaskSetup& setup, const DecodedPlan& P, int j, LiftTermsAtNodes* lift_memo, double* Ie,
                   Vec2* o) {
  const double tau = multibodyNodes().s[j] * P.d2;
  const PlanarState b{P.p2u.pos(tau), P.p2z.pos(tau), P.p2th.pos(tau),
                      P.p2u.vel(tau), P.p2z.vel(tau), P.p2th.vel(tau)};
  // h_w: the planted leg's joint speeds per unit trunk rate (body translation held still).
  const int push = setup.push_leg;
  Vec3 q_push, qdw_push;
  LegPoints pts;
  double excess;
  PlanarState turning = b;
  turning.du = turning.dz = 0;
  turning.dtheta = 1.0;
  const double c = std::cos(b.theta), sn = std::sin(b.theta);
  stanceLeg(setup, turning, setup.rotation(c, sn), push, &q_push, &qdw_push, &pts, &excess);
  // The composite of the planted leg (points recomputed from its angles) and the lifting leg at rest.
  LegPoints push_pts;
  LegInertiaTerms push_terms;
  setup.geom.compute(push, q_push, &push_pts, &qdw_push);
  legInertiaTerms(setup, push, push_pts, qdw_push, &push_terms);
  std::array<const LegInertiaTerms*, kNumLegs> terms{};
  terms[push] = &push_terms;
  terms[setup.lift_leg] = liftTermsAt(setup, P, j, tau, lift_memo);
  double Ic, hw;
  Vec3 com_B;
  compositeFromTerms(setup, terms, &Ic, &hw, &com_B, nullptr);
  *o = setup.toPlane(com_B, 0.0, 0.0, c, sn);
  *Ie = Ic + hw;
}

// o(s) a cubic by least squares through the nodes, into P.p2_ou, p2_oz (tau = t - T1).
void fitOffset(const double* ouj, const double* ozj, DecodedPlan* P) {
  Eigen::Matrix<double, kMultibodyNodes, 1> bu, bz;
  for (int j = 0; j < kMultibodyNodes; ++j) {
    bu[j] = ouj[j];
    bz[j] = ozj[j];
  }
  const auto& qr = multibodyNodes().cubic_fit;
  const Eigen::Vector4d cu4 = qr.solve(bu), cz4 = qr.solve(bz);
  const double us[4] = {cu4[0], cu4[1], cu4[2], cu4[3]}, zs[4] = {cz4[0], cz4[1], cz4[2], cz4[3]};
  P->p2_ou = fromScaled(us, 4, P->d2);
  P->p2_oz = fromScaled(zs, 4, P->d2);
}

// Multibody phase 2 (sagittal flips): with one pair planted the trunk pivots freely about its feet, and the
// multibody robot tracking the planned joints turns by dL/dt = M_c, L = I(q) theta' + h(q, qd) its angular
// momentum about the whole-robot CoM c = B + o, M_c the GRFs' moment about c. Along the motion just solved, at
// nodes over the phase: the effective inertia I_e = I(q) + h_w (h_w: the planted legs' counter-rotation momentum
// per unit trunk rate; 0.20-0.23 against Table I's 0.26 on back flips) and the offset o; the phase is solved
// again with their mean I_e and the GRF moment about B + o(tau) (o fitted by a cubic), twice
// (docs/formulation.md, "stance rotation"). Not modelled: the momentum of the joint motion at theta' = 0 (legs
// stretching, the lifting pair's swing): as a known moment it made this iteration diverge.
bool multibodyPass(const TaskSetup& setup, const Phase2Rotation& rot, DecodedPlan* plan) {
  DecodedPlan& P = *plan;
  const double Is2 = setup.stance_inertia[1];
  bool solved = true;
  LiftTermsAtNodes lift_memo;
  for (int pass = 0; pass < kMultibodyPasses && solved; ++pass) {
    double Iej[kMultibodyNodes], ouj[kMultibodyNodes], ozj[kMultibodyNodes];
    double lw = 0, ww = 0;
    for (int j = 0; j < kMultibodyNodes; ++j) {
      Vec2 o;
      multibodyNode(setup, P, j, &lift_memo, &Iej[j], &o);
      ouj[j] = o.x();
      ozj[j] = o.y();
      const double wt = (j == 0 || j == kMultibodyNodes - 1) ? 0.5 : 1.0;  // trapezoid weights
      lw += wt * Iej[j];
      ww += wt;
    }
    const double Ie = std::min(kEffectiveInertiaMax * Is2, std::max(kEffectiveInertiaMin * Is2, lw / ww));
    fitOffset(ouj, ozj, &P);
    P.stance_inertia2 = Ie;
    P.p2_multibody = true;
    solved = rot.solve(Ie, P.p2_ou, P.p2_oz);
  }
  return solved;
}

// Planar phase 2 from the particular forces fu, fz.
void solvePlanarPhase2(const TaskSetup& setup, const Poly& fu, const Poly& fz, const Poly& minus_g,
                       DecodedPlan* plan) {
  DecodedPlan& P = *plan;
  const PlanarState& s1 = P.s1;
  Phase2Rotation rot{setup,  P,      fu,           fz,     phase2Shape(P.d2), Poly(), Poly(), Poly(),
                     minus_g, Vec2::Zero(), Poly(), Poly(), Poly(),            Poly()};
  // CoM for the particular forces and the shape's displacement.
  rot.cu = integrate(integrate(fu));
  rot.cz = integrate(integrate(fz + minus_g));
  rot.cu.c[0] += s1.u;
  rot.cu.c[1] += s1.du;
  rot.cz.c[0] += s1.z;
  rot.cz.c[1] += s1.dz;
  rot.Phi = integrate(integrate(rot.phi));
  rot.p = planeOf(setup, setup.foot_W[setup.push_leg]);
  rot.prepare();
  if (setup.calibrate_stance_rotation) calibrateStanceInertia(setup, &P);
  bool solved = rot.solve(P.stance_inertia2, Poly(), Poly());
  if (setup.multibody_stance2 && solved) solved = multibodyPass(setup, rot, &P);
  if (!solved) P.residual += 1.0;
}

}  // namespace

void solvePhase2(const TaskSetup& setup, const Phase1End& end1, DecodedPlan* plan) {
  DecodedPlan& P = *plan;
  const double m = setup.mass, g = setup.gravity;
  const PlanarState &s1 = P.s1, &s2 = P.s2;
  const double f0u = end1.Fu1 / m, f0z = end1.Fz1 / m;
  Poly fu = phase2Force(f0u, s1.u, s1.du, s2.u, s2.du, 0.0, P.d2);
  Poly fz = phase2Force(f0z, s1.z, s1.dz, s2.z, s2.dz, g, P.d2);
  if (end1.b2u != 0 || end1.b2z != 0) {
    const Poly phi2 = phase2SecondShape(P.d2);
    fu = fu + end1.b2u * phi2;
    fz = fz + end1.b2z * phi2;
  }
  const Poly minus_g = Poly::constant(-g);
  if (setup.planar()) {
    solvePlanarPhase2(setup, fu, fz, minus_g, &P);
  } else {
    P.p2u = motion(0.0, 0.0, Poly());
    P.p2z = motion(s1.z, s1.dz, fz + minus_g);
    const double a0 = P.p1th.accel(P.d1);
    P.p2th = motion(s1.theta, s1.dtheta, phase2Force(a0, s1.theta, s1.dtheta, s2.theta, s2.dtheta, 0.0, P.d2));
  }
}

}  // namespace jump::planner::decoder
