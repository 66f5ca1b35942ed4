// Group leg_clearance: the legs' collision geoms of the MuJoCo judge (thigh capsule from the hip pitch joint to
// the knee, shank capsule from the knee to short of the foot, foot sphere) stay margins.leg_clearance apart
// between legs that can meet: front vs rear leg of a side (sagittal: RL vs FR in the x-z plane, the same-side
// pair FR/RR seen along y, since FL mirrors FR and RR mirrors RL; yaw: FR/RR and FL/RL in 3-D) and right vs
// left (frontal: FR vs RL in the y-z plane, FR/RR and FL/RL coinciding seen along x). Distances are taken in B
// (rigid motions keep them). j = 0: per sample with either leg of a pair swinging, the largest shortfall (m)
// over its capsule pairs, summed over samples and pairs.
#include <algorithm>
#include <cmath>

#include "constraints/constraints.h"

namespace jump::planner {
namespace {

// One collision geom: a capsule of radius r about segment a-b (a sphere when a == b); half: an upper bound of
// half the segment's length (its 3-D half length: a projection is no longer).
template <class V>
struct Capsule {
  V a, b;
  double r, half;
};

template <class V>
struct LegCapsules {
  std::array<Capsule<V>, 3> c;  // thigh, shank, foot
};

struct LegGeoms {
  double thigh, shank, foot;  // radii
  double shank_trim;          // fraction of knee-foot the shank capsule leaves off (the foot sphere's)
  double thigh_half, shank_half;
};

template <class V, class Proj>
LegCapsules<V> legCapsules(const LegPoints& p, const LegGeoms& g, Proj proj) {
  const V hip = proj(p.hip), knee = proj(p.knee), foot = proj(p.foot);
  const V shank_end = foot + g.shank_trim * (knee - foot);
  return {{{{hip, knee, g.thigh, g.thigh_half}, {knee, shank_end, g.shank, g.shank_half}, {foot, foot, g.foot, 0.0}}}};
}

}  // namespace

namespace {

// Squared distance between segments p1-q1 and p2-q2 (closest points by clamping the line parameters; either may
// be a point).
template <class V>
double segmentDistanceSquared(const V& p1, const V& q1, const V& p2, const V& q2) {
  const V d1 = q1 - p1, d2 = q2 - p2, r = p1 - p2;
  const double a = d1.squaredNorm(), e = d2.squaredNorm(), f = d2.dot(r);
  constexpr double kTiny = 1e-14;
  double s = 0, t = 0;
  if (a <= kTiny && e <= kTiny) return r.squaredNorm();
  if (a <= kTiny) {
    t = std::clamp(f / e, 0.0, 1.0);
  } else {
    const double c = d1.dot(r);
    if (e <= kTiny) {
      s = std::clamp(-c / a, 0.0, 1.0);
    } else {
      const double b = d1.dot(d2), denom = a * e - b * b;
      s = denom > kTiny * a * e ? std::clamp((b * f - c * e) / denom, 0.0, 1.0) : 0.0;  // parallel: any s
      t = (b * s + f) / e;
      if (t < 0.0) {
        t = 0.0;
        s = std::clamp(-c / a, 0.0, 1.0);
      } else if (t > 1.0) {
        t = 1.0;
        s = std::clamp((b - c) / a, 0.0, 1.0);
      }
    }
  }
  return (p1 + s * d1 - (p2 + t * d2)).squaredNorm();
}

}  // namespace

template <class V>
double segmentDistance(const V& p1, const V& q1, const V& p2, const V& q2) {
  return std::sqrt(segmentDistanceSquared(p1, q1, p2, q2));
}
template double segmentDistance<Vec2>(const Vec2&, const Vec2&, const Vec2&, const Vec2&);
template double segmentDistance<Vec3>(const Vec3&, const Vec3&, const Vec3&, const Vec3&);

namespace {

// Largest shortfall of `clearance` between any geom of leg A and any of leg B (0 when all are clear).
template <class V>
double legShortfall(const LegCapsules<V>& A, const LegCapsules<V>& B, double clearance) {
  // Cheap reject of legs apart: boxes about their hip, knee and foot points grown by the largest radius.
  const double grow = clearance + 2.0 * std::max({A.c[0].r, A.c[1].r, A.c[2].r, B.c[0].r, B.c[1].r, B.c[2].r});
  const V a_lo = A.c[0].a.cwiseMin(A.c[0].b).cwiseMin(A.c[2].a), a_hi = A.c[0].a.cwiseMax(A.c[0].b).cwiseMax(A.c[2].a);
  const V b_lo = B.c[0].a.cwiseMin(B.c[0].b).cwiseMin(B.c[2].a), b_hi = B.c[0].a.cwiseMax(B.c[0].b).cwiseMax(B.c[2].a);
  if (((a_lo - b_hi).array() > grow).any() || ((b_lo - a_hi).array() > grow).any()) return 0.0;
  double worst = 0.0;
  for (const Capsule<V>& ca : A.c)
    for (const Capsule<V>& cb : B.c) {
      const double need = ca.r + cb.r + clearance;
      // Cheap reject: bounding spheres about the segments' midpoints.
      const double reach = need + ca.half + cb.half;
      if ((0.5 * (ca.a + ca.b - cb.a - cb.b)).squaredNorm() >= reach * reach) continue;
      const double d2 = segmentDistanceSquared(ca.a, ca.b, cb.a, cb.b);
      if (d2 < need * need) worst = std::max(worst, need - std::sqrt(d2));
    }
  return worst;
}

class LegClearance : public Constraint {
 public:
  ConstraintGroup group() const override { return ConstraintGroup::kLegClearance; }
  void evaluate(const ConstraintContext& c, GroupViolations* v) const override {
    const TaskSetup& su = c.setup;
    const PlannerConfig& cfg = *su.config;
    const double Ls = su.robot.shank_link_length, rf = su.robot.foot_radius;
    const double trim = std::clamp((rf + cfg.shank_radius) / Ls, 0.0, 1.0);
    const LegGeoms r{cfg.thigh_radius, cfg.shank_radius, rf, trim, 0.5 * su.robot.thigh_link_length,
                     0.5 * (1.0 - trim) * Ls};
    // On the coarse grid 0.1 * tighten m more, as the heights and obstacles ask (swings move between samples).
    const double clearance = cfg.leg_clearance + 0.1 * c.tighten;
    double sum = 0.0;
    if (su.kind == ModelKind::kYaw) {
      auto id = [](const Vec3& p) { return p; };
      for (const Sample& s : c.samples)
        for (const auto& [front, rear] : {std::pair{kFR, kRR}, std::pair{kFL, kRL}}) {
          if (s.contact[front] && s.contact[rear]) continue;
          sum += legShortfall(legCapsules<Vec3>(s.pts[front], r, id), legCapsules<Vec3>(s.pts[rear], r, id),
                              clearance);
        }
    } else {
      // The plane's in-body axis: x (sagittal) or y (frontal), and z.
      const int ax = su.kind == ModelKind::kSagittal ? 0 : 1;
      auto proj = [ax](const Vec3& p) { return Vec2(p[ax], p.z()); };
      for (const Sample& s : c.samples) {
        if (s.contact[kFR] && s.contact[kRL]) continue;
        sum += legShortfall(legCapsules<Vec2>(s.pts[kFR], r, proj), legCapsules<Vec2>(s.pts[kRL], r, proj),
                            clearance);
      }
    }
    (*v)[0] += sum;
  }
};

}  // namespace

std::unique_ptr<Constraint> makeLegClearanceConstraint() { return std::make_unique<LegClearance>(); }

}  // namespace jump::planner
