// Flight: the joint-space swing of each leg and the rotation of a multibody robot in flight. The angular
// momentum L about the whole-robot CoM is conserved; the trunk turns at (L - h) / I(q) where I(q) is the
// composite inertia of the posture and h the legs' own angular momentum relative to the trunk (the
// mass model of jump/composite_inertia.h: ab/ad mass at the hip pitch joint, thigh and shank as rods).
#include <cmath>

#include "jump/interpolation.h"
#include "jump_model.h"

namespace jump::planner {

SwingSegment Swing::eval(double t, Vec3* q, Vec3* qd) const {
  if (t <= t0) {
    *q = q0;
    *qd = qd0;
  } else if (t < t_tucked) {
    // Cubic Hermite from (q0, qd0) to (q_tuck, 0).
    const double h = t_tucked - t0, s = (t - t0) / h, s2 = s * s, s3 = s2 * s;
    const double h00 = 2 * s3 - 3 * s2 + 1, h10 = s3 - 2 * s2 + s, h01 = -2 * s3 + 3 * s2;
    const double d00 = 6 * s2 - 6 * s, d10 = 3 * s2 - 4 * s + 1, d01 = -6 * s2 + 6 * s;
    *q = h00 * q0 + (h10 * h) * qd0 + h01 * q_tuck;
    *qd = (d00 / h) * q0 + d10 * qd0 + (d01 / h) * q_tuck;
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
                          const std::array<const LegPoints*, kNumLegs>* known) {
  const RobotModel& r = setup.robot;
  const Vec3& n = setup.normal_W;  // in B the normal axis has the same coordinates
  const bool planar = setup.planar();
  auto proj = [&](const Vec3& v) -> Vec3 { return v - v.dot(n) * n; };
  double I = n.dot(setup.trunk_inertia * n);
  Vec3 h = Vec3::Zero(), msum_p = Vec3::Zero(), msum_v = Vec3::Zero();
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
    const Vec3 hip = proj(p.hip), knee = proj(p.knee), foot = proj(p.foot);
    const Vec3 vh = proj(p.hip_vel), vk = proj(p.knee_vel), vf = proj(p.foot_vel);
    const double ma = weight * r.abad_link_mass, mt = weight * r.thigh_mass, ms = weight * r.shank_mass;
    // Point masses at the element centres.
    const Vec3 ct = 0.5 * (hip + knee), cs = 0.5 * (knee + foot);
    const Vec3 vt = 0.5 * (vh + vk), vs = 0.5 * (vk + vf);
    I += ma * hip.squaredNorm() + mt * ct.squaredNorm() + ms * cs.squaredNorm();
    h += ma * hip.cross(vh) + mt * ct.cross(vt) + ms * cs.cross(vs);
    // Rods spinning about their centres: I = m L^2 / 12 about the normal, h = m/12 d x d'.
    const Vec3 dt = knee - hip, ds = foot - knee;
    I += mt / 12.0 * dt.squaredNorm() + ms / 12.0 * ds.squaredNorm();
    h += mt / 12.0 * dt.cross(vk - vh) + ms / 12.0 * ds.cross(vf - vk);
    msum_p += ma * hip + mt * ct + ms * cs;
    msum_v += ma * vh + mt * vt + ms * vs;
    mtot += ma + mt + ms;
  }
  // Shift to the composite CoM c: I_c = I_B - M |c|^2, h_c = h_B - M c x c'.
  const Vec3 c = msum_p / mtot, cv = msum_v / mtot;
  I -= mtot * c.squaredNorm();
  h -= mtot * c.cross(cv);
  *inertia = I;
  *internal = n.dot(h);
}

namespace {
constexpr int kFlightLegs[4] = {kFR, kRL, kFL, kRR};  // counted legs first (planar: the first two)

// Points of the counted legs at rest in postures q, and the composite inertia / internal momentum there.
void restPostures(const TaskSetup& setup, const std::array<Vec3, kNumLegs>& q, std::array<LegPoints, kNumLegs>* pts,
                  double* inertia, double* internal) {
  const Vec3 zero = Vec3::Zero();
  const std::array<Vec3, kNumLegs> qd{};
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

}  // namespace jump::planner
