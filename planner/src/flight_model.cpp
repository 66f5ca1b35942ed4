// Flight: the joint-space swing of each leg and the rotation of a multibody robot in flight. The angular
// momentum L about the whole-robot CoM is conserved; the trunk turns at (L - h) / I(q) where I(q) is the
// composite inertia of the posture and h the legs' own angular momentum relative to the trunk (the
// mass model of jump/composite_inertia.h: ab/ad mass at the hip pitch joint, thigh and shank as rods).
#include <cmath>

#include "jump/interpolation.h"
#include "jump_model.h"

namespace jump::planner {
namespace {

// Cubic Hermite from (p0, v0) to (p1, 0) over a span h, at s = (t - start) / h in [0, 1]: value and rate.
template <typename T>
void hermiteToRest(const T& p0, const T& v0, const T& p1, double h, double s, T* p, T* v) {
  const double s2 = s * s, s3 = s2 * s;
  const double h00 = 2 * s3 - 3 * s2 + 1, h10 = s3 - 2 * s2 + s, h01 = -2 * s3 + 3 * s2;
  const double d00 = 6 * s2 - 6 * s, d10 = 3 * s2 - 4 * s + 1, d01 = -6 * s2 + 6 * s;
  *p = h00 * p0 + (h10 * h) * v0 + h01 * p1;
  *v = (d00 / h) * p0 + d10 * v0 + (d01 / h) * p1;
}

}  // namespace

SwingSegment Swing::eval(double t, Vec3* q, Vec3* qd) const {
  if (t <= t0) {
    *q = q0;
    *qd = qd0;
  } else if (t < t_tucked) {
    const double h = t_tucked - t0;
    hermiteToRest(q0, qd0, q_tuck, h, (t - t0) / h, q, qd);
    if (t_knee_tucked > t0 && t_knee_tucked < t_tucked) {
      // Knee first: its own Hermite over [t0, t_knee_tucked], then held.
      if (t >= t_knee_tucked) {
        (*q)[2] = q_tuck[2];
        (*qd)[2] = 0.0;
      } else {
        const double hk = t_knee_tucked - t0;
        hermiteToRest(q0[2], qd0[2], q_tuck[2], hk, (t - t0) / hk, &(*q)[2], &(*qd)[2]);
      }
    }
  } else if (t < t_untuck) {
    *q = q_tuck;
    *qd = Vec3::Zero();
    return SwingSegment::kTucked;
  } else if (t < t_landed) {
    const double h = t_landed - t_untuck, s = (t - t_untuck) / h;
    *q = q_tuck + smootherstep(s) * (q_land - q_tuck);
    *qd = (smootherstepDerivative(s) / h) * (q_land - q_tuck);
  } else {
    *q = q_land;
    *qd = Vec3::Zero();
    return SwingSegment::kLanded;
  }
  return SwingSegment::kMoving;
}

void compositeAboutNormal(const TaskSetup& setup, const std::array<Vec3, kNumLegs>& q,
                          const std::array<Vec3, kNumLegs>& qd, double* inertia, double* internal,
                          std::array<LegPoints, kNumLegs>* points,
                          const std::array<const LegPoints*, kNumLegs>* known, Vec3* com_B) {
  // The normal is a coordinate axis k of B (y sagittal, x frontal, z yaw): projecting onto the plane drops
  // coordinate k, and the normal component of a x b is a[i1] b[i2] - a[i2] b[i1] with i1, i2 the next two
  // axes. Written in those two coordinates, with the operations of the vector form in the same order
  // (bit-identical to it).
  const RobotModel& r = setup.robot;
  const int k = setup.kind == ModelKind::kSagittal ? 1 : setup.kind == ModelKind::kFrontal ? 0 : 2;
  const int i1 = (k + 1) % 3, i2 = (k + 2) % 3;
  struct P2 {
    double a, b;
  };
  auto in = [&](const Vec3& v) { return P2{v[i1], v[i2]}; };
  auto sq = [](const P2& v) { return v.a * v.a + v.b * v.b; };
  auto cross = [](const P2& x, const P2& y) { return x.a * y.b - x.b * y.a; };
  auto mid = [](const P2& x, const P2& y) { return P2{0.5 * (x.a + y.a), 0.5 * (x.b + y.b)}; };
  auto diff = [](const P2& x, const P2& y) { return P2{x.a - y.a, x.b - y.b}; };
  const bool planar = setup.planar();
  double I = setup.trunk_inertia(k, k);
  double h = 0;
  P2 msum_p{0, 0}, msum_v{0, 0};
  double mtot = r.trunk_mass;
  const int legs[4] = {kFR, kRL, kFL, kRR};
  const int count = planar ? 2 : 4;
  const double weight = planar ? 2.0 : 1.0;  // a planar leg stands for its pair
  for (int i = 0; i < count; ++i) {
    const int leg = legs[i];
    LegPoints local;
    const LegPoints* given = known ? (*known)[leg] : nullptr;
    if (given && points) (*points)[leg] = *given;
    if (!given) setup.geom.compute(leg, q[leg], points ? &(*points)[leg] : &local, &qd[leg]);
    const LegPoints& p = given ? *given : points ? (*points)[leg] : local;
    const P2 hip = in(p.hip), knee = in(p.knee), foot = in(p.foot);
    const P2 vh = in(p.hip_vel), vk = in(p.knee_vel), vf = in(p.foot_vel);
    const double ma = weight * r.abad_link_mass, mt = weight * r.thigh_mass, ms = weight * r.shank_mass;
    // Point masses at the element centres.
    const P2 ct = mid(hip, knee), cs = mid(knee, foot);
    const P2 vt = mid(vh, vk), vs = mid(vk, vf);
    I += ma * sq(hip) + mt * sq(ct) + ms * sq(cs);
    h += ma * cross(hip, vh) + mt * cross(ct, vt) + ms * cross(cs, vs);
    // Rods spinning about their centres: I = m L^2 / 12 about the normal, h = m/12 d x d'.
    const P2 dt = diff(knee, hip), ds = diff(foot, knee);
    I += mt / 12.0 * sq(dt) + ms / 12.0 * sq(ds);
    h += mt / 12.0 * cross(dt, diff(vk, vh)) + ms / 12.0 * cross(ds, diff(vf, vk));
    msum_p.a += ma * hip.a + mt * ct.a + ms * cs.a;
    msum_p.b += ma * hip.b + mt * ct.b + ms * cs.b;
    msum_v.a += ma * vh.a + mt * vt.a + ms * vs.a;
    msum_v.b += ma * vh.b + mt * vt.b + ms * vs.b;
    mtot += ma + mt + ms;
  }
  // Shift to the composite CoM c: I_c = I_B - M |c|^2, h_c = h_B - M c x c'.
  const P2 c{msum_p.a / mtot, msum_p.b / mtot}, cv{msum_v.a / mtot, msum_v.b / mtot};
  I -= mtot * sq(c);
  h -= mtot * cross(c, cv);
  *inertia = I;
  *internal = h;
  if (com_B) {
    com_B->setZero();
    (*com_B)[i1] = c.a;
    (*com_B)[i2] = c.b;
  }
}

namespace {
constexpr int kFlightLegs[4] = {kFR, kRL, kFL, kRR};  // counted legs first (planar: the first two)

// Points of the counted legs at rest in postures q, and the composite inertia / internal momentum there.
void restPostures(const TaskSetup& setup, const std::array<Vec3, kNumLegs>& q, std::array<LegPoints, kNumLegs>* pts,
                  double* inertia, double* internal) {
  const Vec3 zero = Vec3::Zero();
  std::array<Vec3, kNumLegs> qd;
  qd.fill(Vec3::Zero());
  std::array<const LegPoints*, kNumLegs> known{};
  const int count = setup.planar() ? 2 : 4;
  for (int i = 0; i < count; ++i) {
    const int leg = kFlightLegs[i];
    setup.geom.compute(leg, q[leg], &(*pts)[leg], &zero);
    known[leg] = &(*pts)[leg];
  }
  compositeAboutNormal(setup, q, qd, inertia, internal, nullptr, &known);
}
}  // namespace

void computeLandedRest(const TaskSetup& setup, DecodedPlan* plan) {
  RestPostures& r = plan->rest;
  for (int leg = 0; leg < kNumLegs; ++leg) r.q_landed[leg] = setup.q_land[leg];
  restPostures(setup, r.q_landed, &r.landed, &r.I_landed, &r.h_landed);
  r.has_landed = true;
}

void computeTuckedRest(const TaskSetup& setup, DecodedPlan* plan) {
  RestPostures& r = plan->rest;
  for (int leg = 0; leg < kNumLegs; ++leg) r.q_tucked[leg] = plan->swing[leg].q_tuck;
  restPostures(setup, r.q_tucked, &r.tucked, &r.I_tucked, &r.h_tucked);
  r.has_tucked = true;
}

void flightComposite(const TaskSetup& setup, const DecodedPlan& plan, double t, std::array<Vec3, kNumLegs>* q,
                     std::array<Vec3, kNumLegs>* qd, double* inertia, double* internal,
                     std::array<LegPoints, kNumLegs>* points) {
  const int count = setup.planar() ? 2 : 4;
  std::array<const LegPoints*, kNumLegs> known{};
  bool all_tucked = true, all_landed = true;
  for (int i = 0; i < count; ++i) {
    const int leg = kFlightLegs[i];
    const SwingSegment seg = plan.swing[leg].eval(t, &(*q)[leg], &(*qd)[leg]);
    all_tucked = all_tucked && seg == SwingSegment::kTucked;
    all_landed = all_landed && seg == SwingSegment::kLanded;
    const RestPostures& r = plan.rest;
    if (seg == SwingSegment::kTucked && r.has_tucked && (*q)[leg] == r.q_tucked[leg]) known[leg] = &r.tucked[leg];
    else if (seg == SwingSegment::kLanded && r.has_landed && (*q)[leg] == r.q_landed[leg]) known[leg] = &r.landed[leg];
    else all_tucked = all_landed = false;  // moving, or a posture the cache does not hold
  }
  if (all_tucked || all_landed) {
    *inertia = all_tucked ? plan.rest.I_tucked : plan.rest.I_landed;
    *internal = all_tucked ? plan.rest.h_tucked : plan.rest.h_landed;
    if (points)
      for (int i = 0; i < count; ++i) (*points)[kFlightLegs[i]] = *known[kFlightLegs[i]];
    return;
  }
  compositeAboutNormal(setup, *q, *qd, inertia, internal, points, &known);
}

double flightRate(const TaskSetup& setup, const DecodedPlan& plan, double L, double t) {
  std::array<Vec3, kNumLegs> q, qd;
  double I, h;
  flightComposite(setup, plan, t, &q, &qd, &I, &h);
  return (L - h) / I;
}

}  // namespace jump::planner
