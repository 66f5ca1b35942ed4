// Flight: the joint-space swing of each leg and the rotation of a multibody robot in flight. The angular
// momentum L about the whole-robot CoM is conserved; the trunk turns at (L - h) / I(q) where I(q) is the
// composite inertia of the posture and h the legs' own angular momentum relative to the trunk (the robot's
// links, jump/composite_inertia.h).
#include <cmath>

#include "jump/interpolation.h"
#include "formulation/jump_model.h"

namespace jump::planner {
namespace {

constexpr int kFlightLegs[4] = {kFR, kRL, kFL, kRR};  // counted legs first (planar: the first two)

// The coordinate axis k of B along the normal: y sagittal, x frontal, z yaw.
int normalAxisOf(const TaskSetup& setup) {
  return setup.kind == ModelKind::kSagittal ? 1 : setup.kind == ModelKind::kFrontal ? 0 : 2;
}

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

void legInertiaTerms(const TaskSetup& setup, int leg, const LegPoints& p, const Vec3& qd, LegInertiaTerms* out) {
  // About the normal n (a coordinate axis k of B: y sagittal, x frontal, z yaw), with the robot's links
  // (jump/composite_inertia.h): I_n = sum of n.R I R^T n + m |c x n|^2 over the trunk and the links, and the
  // legs' momentum relative to the trunk h_n = sum of n.(R I R^T w) + m n.(c x c').
  const int k = normalAxisOf(setup);
  const double weight = setup.planar() ? 2.0 : 1.0;  // a planar leg stands for its pair
  std::array<LinkMotion, kJointsPerLeg> links;
  setup.mass_model.motions(leg, p, qd, &links);
  for (int l = 0; l < kJointsPerLeg; ++l) {
    const LinkInertial& li = setup.mass_model.link(leg, l);
    const LinkMotion& m = links[l];
    // n.R I R^T v = (I r)^T (R^T v) with r = R^T n, the k-th row of R.
    const Vec3 r = m.R.row(k).transpose();
    const Vec3 Ir = li.inertia * r;
    const double mass = weight * li.mass;
    out->I[l] = weight * r.dot(Ir) + mass * (m.com.squaredNorm() - m.com[k] * m.com[k]);
    out->h[l] = weight * Ir.dot(m.R.transpose() * m.omega) + mass * m.com.cross(m.com_vel)[k];
    out->mp[l] = mass * m.com;
    out->mv[l] = mass * m.com_vel;
    out->mass[l] = mass;
  }
}

void compositeFromTerms(const TaskSetup& setup, const std::array<const LegInertiaTerms*, kNumLegs>& terms,
                        double* inertia, double* internal, Vec3* com_B, Vec3* com_vel_B) {
  // The legs' terms summed in the order FR, RL (, FL, RR), link by link, then shifted from B to the composite
  // CoM c (its component along n dropped: the rotation is about n): I_c = I_B - M |c x n|^2, h_c = h_B - M n.(c x c').
  const int k = normalAxisOf(setup);
  double I = setup.robot.trunk_inertia_B[k];
  double h = 0;
  Vec3 msum_p = Vec3::Zero(), msum_v = Vec3::Zero();
  double mtot = setup.robot.trunk_mass;
  const int count = setup.planar() ? 2 : 4;
  for (int i = 0; i < count; ++i) {
    const LegInertiaTerms& t = *terms[kFlightLegs[i]];
    for (int l = 0; l < kJointsPerLeg; ++l) {
      I += t.I[l];
      h += t.h[l];
      msum_p += t.mp[l];
      msum_v += t.mv[l];
      mtot += t.mass[l];
    }
  }
  Vec3 c = Vec3::Zero(), cv = Vec3::Zero();
  for (int i = 0; i < 3; ++i)
    if (i != k) {
      c[i] = msum_p[i] / mtot;
      cv[i] = msum_v[i] / mtot;
    }
  I -= mtot * c.squaredNorm();
  h -= mtot * c.cross(cv)[k];
  *inertia = I;
  *internal = h;
  if (com_B) *com_B = c;
  if (com_vel_B) *com_vel_B = cv;
}

void compositeAboutNormal(const TaskSetup& setup, const std::array<Vec3, kNumLegs>& q,
                          const std::array<Vec3, kNumLegs>& qd, double* inertia, double* internal,
                          std::array<LegPoints, kNumLegs>* points,
                          const std::array<const LegPoints*, kNumLegs>* known, Vec3* com_B, Vec3* com_vel_B,
                          const std::array<const LegInertiaTerms*, kNumLegs>* known_terms) {
  std::array<LegInertiaTerms, kNumLegs> terms;
  std::array<const LegInertiaTerms*, kNumLegs> given{};
  const int count = setup.planar() ? 2 : 4;
  for (int i = 0; i < count; ++i) {
    const int leg = kFlightLegs[i];
    LegPoints local;
    const LegPoints* known_pts = known ? (*known)[leg] : nullptr;
    if (known_pts && points) (*points)[leg] = *known_pts;
    if (known_pts && known_terms && (given[leg] = (*known_terms)[leg])) continue;
    if (!known_pts) setup.geom.compute(leg, q[leg], points ? &(*points)[leg] : &local, &qd[leg]);
    const LegPoints& p = known_pts ? *known_pts : points ? (*points)[leg] : local;
    legInertiaTerms(setup, leg, p, qd[leg], &terms[leg]);
    given[leg] = &terms[leg];
  }
  compositeFromTerms(setup, given, inertia, internal, com_B, com_vel_B);
}

namespace {

// Points of the counted legs at rest in postures q, their terms, and the composite inertia / internal momentum there.
void restPostures(const TaskSetup& setup, const std::array<Vec3, kNumLegs>& q, std::array<LegPoints, kNumLegs>* pts,
                  std::array<LegInertiaTerms, kNumLegs>* terms, double* inertia, double* internal, Vec3* com_B) {
  const Vec3 zero = Vec3::Zero();
  std::array<const LegInertiaTerms*, kNumLegs> given{};
  const int count = setup.planar() ? 2 : 4;
  for (int i = 0; i < count; ++i) {
    const int leg = kFlightLegs[i];
    setup.geom.compute(leg, q[leg], &(*pts)[leg], &zero);
    legInertiaTerms(setup, leg, (*pts)[leg], zero, &(*terms)[leg]);
    given[leg] = &(*terms)[leg];
  }
  compositeFromTerms(setup, given, inertia, internal, com_B, nullptr);
}
}  // namespace

RestPostures landedRest(const TaskSetup& setup) {
  RestPostures r;
  for (int leg = 0; leg < kNumLegs; ++leg) r.q_landed[leg] = setup.q_land[leg];
  restPostures(setup, r.q_landed, &r.landed, &r.landed_terms, &r.I_landed, &r.h_landed, &r.com_landed);
  r.has_landed = true;
  return r;
}

void computeLandedRest(const TaskSetup& setup, DecodedPlan* plan) {
  // The tuck part of landed_rest is unset, as that of a fresh plan.
  plan->rest = setup.landed_rest;
}

void computeTuckedRest(const TaskSetup& setup, DecodedPlan* plan) {
  RestPostures& r = plan->rest;
  for (int leg = 0; leg < kNumLegs; ++leg) r.q_tucked[leg] = plan->swing[leg].q_tuck;
  restPostures(setup, r.q_tucked, &r.tucked, &r.tucked_terms, &r.I_tucked, &r.h_tucked, &r.com_tucked);
  r.has_tucked = true;
}

void flightComposite(const TaskSetup& setup, const DecodedPlan& plan, double t, std::array<Vec3, kNumLegs>* q,
                     std::array<Vec3, kNumLegs>* qd, double* inertia, double* internal,
                     std::array<LegPoints, kNumLegs>* points, Vec3* com_B, Vec3* com_vel_B, SwingTermsMemo* memo) {
  const int count = setup.planar() ? 2 : 4;
  std::array<const LegPoints*, kNumLegs> known{};
  std::array<const LegInertiaTerms*, kNumLegs> terms{};
  bool all_tucked = true, all_landed = true;
  const RestPostures& r = plan.rest;
  for (int i = 0; i < count; ++i) {
    const int leg = kFlightLegs[i];
    const SwingSegment seg = plan.swing[leg].eval(t, &(*q)[leg], &(*qd)[leg]);
    all_tucked = all_tucked && seg == SwingSegment::kTucked;
    all_landed = all_landed && seg == SwingSegment::kLanded;
    if (seg == SwingSegment::kTucked && r.has_tucked && (*q)[leg] == r.q_tucked[leg]) {
      known[leg] = &r.tucked[leg];
      terms[leg] = &r.tucked_terms[leg];
    } else if (seg == SwingSegment::kLanded && r.has_landed && (*q)[leg] == r.q_landed[leg]) {
      known[leg] = &r.landed[leg];
      terms[leg] = &r.landed_terms[leg];
    } else {
      all_tucked = all_landed = false;  // moving, or a posture the cache does not hold
    }
  }
  if (all_tucked || all_landed) {
    *inertia = all_tucked ? r.I_tucked : r.I_landed;
    *internal = all_tucked ? r.h_tucked : r.h_landed;
    if (com_B) *com_B = all_tucked ? r.com_tucked : r.com_landed;
    if (com_vel_B) com_vel_B->setZero();
    if (points)
      for (int i = 0; i < count; ++i) (*points)[kFlightLegs[i]] = *known[kFlightLegs[i]];
    return;
  }
  // Legs at rest in a cached posture take its terms (motions at zero joint speed); the others are computed.
  std::array<LegInertiaTerms, kNumLegs> fresh;
  for (int i = 0; i < count; ++i) {
    const int leg = kFlightLegs[i];
    if (known[leg]) {
      if (points) (*points)[leg] = *known[leg];
      continue;
    }
    const bool memoised = !points && memo && leg == memo->leg;
    if (memoised && (terms[leg] = memo->find(t))) continue;
    LegPoints local;
    LegPoints& p = points ? (*points)[leg] : local;
    setup.geom.compute(leg, (*q)[leg], &p, &(*qd)[leg]);
    legInertiaTerms(setup, leg, p, (*qd)[leg], &fresh[leg]);
    terms[leg] = &fresh[leg];
    if (memoised && memo->size < SwingTermsMemo::kCapacity) {
      memo->t[memo->size] = t;
      memo->terms[memo->size++] = fresh[leg];
    }
  }
  compositeFromTerms(setup, terms, inertia, internal, com_B, com_vel_B);
}

double flightRate(const TaskSetup& setup, const DecodedPlan& plan, double L, double t, SwingTermsMemo* memo,
                  Vec3* com_B, Vec3* com_vel_B) {
  std::array<Vec3, kNumLegs> q, qd;
  double I, h;
  flightComposite(setup, plan, t, &q, &qd, &I, &h, nullptr, com_B, com_vel_B, memo);
  return (L - h) / I;
}

}  // namespace jump::planner
