// Point, segment and rotated-box penetration depths against an axis-aligned rectangle (infinite sides
// allowed). Depth > 0 means inside; it grows with the penetration so the optimiser sees a slope.
#include <algorithm>
#include <cmath>

#include "constraints/constraints.h"

namespace jump::planner {
namespace {
constexpr double kBig = 1e3;  // stands for an infinite side
double fin(double v) { return std::max(-kBig, std::min(kBig, v)); }
}  // namespace

double pointDepth(const Rect2& r, const Vec2& p) {
  return std::min({p.x() - fin(r.u_lo), fin(r.u_hi) - p.x(), p.y() - fin(r.z_lo), fin(r.z_hi) - p.y()});
}

double segmentDepth(const Rect2& r, const Vec2& a, const Vec2& b) {
  // Liang-Barsky clip of a + s (b - a), s in [0, 1].
  const Vec2 d = b - a;
  double s0 = 0.0, s1 = 1.0;
  const double lo[2] = {fin(r.u_lo), fin(r.z_lo)}, hi[2] = {fin(r.u_hi), fin(r.z_hi)};
  for (int ax = 0; ax < 2; ++ax) {
    if (std::abs(d[ax]) < 1e-15) {
      if (a[ax] <= lo[ax] || a[ax] >= hi[ax]) return 0.0;
      continue;
    }
    double t0 = (lo[ax] - a[ax]) / d[ax], t1 = (hi[ax] - a[ax]) / d[ax];
    if (t0 > t1) std::swap(t0, t1);
    s0 = std::max(s0, t0);
    s1 = std::min(s1, t1);
    if (s0 >= s1) return 0.0;
  }
  const Vec2 mid = a + 0.5 * (s0 + s1) * d;
  return std::max(1e-4, pointDepth(r, mid));
}

double boxDepth(const Rect2& r, const Vec2& c, const Vec2& ea, const Vec2& ez, double ha, double hz) {
  const Vec2 rc(0.5 * (fin(r.u_lo) + fin(r.u_hi)), 0.5 * (fin(r.z_lo) + fin(r.z_hi)));
  const Vec2 rh(0.5 * (fin(r.u_hi) - fin(r.u_lo)), 0.5 * (fin(r.z_hi) - fin(r.z_lo)));
  const Vec2 axes[4] = {Vec2(1, 0), Vec2(0, 1), ea, ez};
  double depth = 1e300;
  for (const Vec2& n : axes) {
    const double box_r = ha * std::abs(ea.dot(n)) + hz * std::abs(ez.dot(n));
    const double rect_r = rh.x() * std::abs(n.x()) + rh.y() * std::abs(n.y());
    const double overlap = box_r + rect_r - std::abs((c - rc).dot(n));
    if (overlap <= 0) return 0.0;
    depth = std::min(depth, overlap);
  }
  return depth;
}

}  // namespace jump::planner
