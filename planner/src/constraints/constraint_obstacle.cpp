// Group obstacle (paper III-C, Fig. 5): hips, knees, feet and the trunk box stay out of every obstacle
// rectangle enlarged by the safety margin. Swept: the path of every tracked point between consecutive
// samples is a segment that must not enter a rectangle (j = 0), the leg links at each sample (j = 1),
// and the trunk box at each sample plus its corners' paths (j = 2), so nothing tunnels between samples.
#include <algorithm>

#include "constraints/constraints.h"

namespace jump::planner {
namespace {

struct Tracked {
  std::array<Vec2, 16> p;  // per leg: ab/ad, hip, knee, foot (x2 legs) + 4 trunk corners
  int n = 0;
};

class ObstacleAvoidance : public Constraint {
 public:
  ConstraintGroup group() const override { return ConstraintGroup::kObstacle; }
  void evaluate(const ConstraintContext& c, GroupViolations* v) const override {
    const TaskSetup& su = c.setup;
    if (su.obstacles_nonfoot.empty() || !su.planar()) return;
    const bool frontal = su.kind == ModelKind::kFrontal;
    const double ha = 0.5 * (frontal ? su.robot.trunk_size.y() : su.robot.trunk_size.x());
    const double hz = 0.5 * su.robot.trunk_size.z();
    const Vec3 ea_B = frontal ? Vec3::UnitY() : Vec3::UnitX();
    // Frontal tasks: on the optimiser's coarse grid every obstacle grows by 0.1 * tighten m (3 mm), as the
    // heights do, so that a pushing leg's links grazing the margin between stance samples stay outside on the
    // final 1 ms check (left_flip_over_27cm: coarse-feasible plans missed it by 0.2-1 mm otherwise). The same for
    // sagittal jumps over obstacles (the window: curved flight paths between the coarse flight samples).
    const double grow = frontal || su.over_obstacle ? 0.1 * c.tighten : 0.0;
    auto grown = [grow](const std::vector<Rect2>& in, std::vector<Rect2>* out) {
      out->assign(in.begin(), in.end());
      for (Rect2& r : *out) r = Rect2{r.u_lo - grow, r.u_hi + grow, r.z_lo - grow, r.z_hi + grow};
    };
    // Per-thread scratch (no allocation in steady state), filled only when grow > 0.
    thread_local std::vector<Rect2> grown_nonfoot, grown_foot;
    if (grow > 0) {
      grown(su.obstacles_nonfoot, &grown_nonfoot);
      grown(su.obstacles_foot, &grown_foot);
    }
    const std::vector<Rect2>& obstacles_nonfoot = grow > 0 ? grown_nonfoot : su.obstacles_nonfoot;
    const std::vector<Rect2>& obstacles_foot = grow > 0 ? grown_foot : su.obstacles_foot;
    // The sums in registers (added to in the same order as into *v).
    double paths = (*v)[0], links = (*v)[1], trunk = (*v)[2];
    Tracked prev;
    for (size_t k = 0; k < c.samples.size(); ++k) {
      const Sample& s = c.samples[k];
      const PlanarState& b = s.body;
      auto W = [&](const Vec3& p_B) { return su.toPlane(p_B, b.u, b.z, s.cth, s.sth); };
      Tracked cur;
      for (int i = 0; i < 2; ++i) {
        const LegPoints& p = s.pts[su.checkedLeg(i)];
        cur.p[cur.n++] = W(p.abad);
        cur.p[cur.n++] = W(p.hip);
        cur.p[cur.n++] = W(p.knee);
        cur.p[cur.n++] = W(p.foot);
      }
      for (double sa : {-1.0, 1.0})
        for (double sz : {-1.0, 1.0}) cur.p[cur.n++] = W(sa * ha * ea_B + Vec3(0, 0, sz * hz));
      const Vec2 centre = W(Vec3::Zero());
      const Vec2 ea = W(ea_B) - centre, ez = W(Vec3::UnitZ()) - centre;

      for (size_t o = 0; o < obstacles_nonfoot.size(); ++o) {
        for (int idx = 0; idx < cur.n; ++idx) {
          const bool foot = idx == 3 || idx == 7;
          const Rect2& r = foot ? obstacles_foot[o] : obstacles_nonfoot[o];
          // Stance feet stand on the take-off ground: only flight paths count for them.
          if (foot && s.contact[su.checkedLeg(idx / 4)]) continue;
          if (k > 0) paths += segmentDepth(r, prev.p[idx], cur.p[idx]);
          else paths += std::max(0.0, pointDepth(r, cur.p[idx]));
        }
        const Rect2& r = obstacles_nonfoot[o];
        for (int i = 0; i < 2; ++i) {
          const int b0 = 4 * i;
          links += segmentDepth(r, cur.p[b0], cur.p[b0 + 1]) + segmentDepth(r, cur.p[b0 + 1], cur.p[b0 + 2]);
          // The shank ends in the foot: it is held to the feet's rectangle, which for a raised landing surface
          // lets the foot end reach the top it lands on (the same rectangle for other obstacles).
          if (!s.contact[su.checkedLeg(i)]) links += segmentDepth(obstacles_foot[o], cur.p[b0 + 2], cur.p[b0 + 3]);
        }
        trunk += boxDepth(r, centre, ea, ez, ha, hz);
      }
      prev = cur;
    }
    (*v)[0] = paths;
    (*v)[1] = links;
    (*v)[2] = trunk;
  }
};

}  // namespace

std::unique_ptr<Constraint> makeObstacleConstraint() { return std::make_unique<ObstacleAvoidance>(); }

}  // namespace jump::planner
