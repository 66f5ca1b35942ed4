// Group joint_height (paper III-C "joint position"): hips and knees (j = 0) and the trunk's corners
// (j = 2) stay z_min above the local surface (ground or desk); j = 1: a swinging foot stays above it.
#include <algorithm>

#include "constraints/constraints.h"

namespace jump::planner {
namespace {

class JointHeight : public Constraint {
 public:
  ConstraintGroup group() const override { return ConstraintGroup::kJointHeight; }
  void evaluate(const ConstraintContext& c, GroupViolations* v) const override {
    const TaskSetup& su = c.setup;
    const double zmin = su.config->z_min + 0.1 * c.tighten, ha = trunkHalf(su), hz = 0.5 * su.robot.trunk_size.z();
    // The sums in registers (added to in the same order as into *v).
    double links = (*v)[0], feet = (*v)[1], corners = (*v)[2];
    for (const Sample& s : c.samples) {
      const PlanarState& b = s.body;
      auto deficit = [&](const Vec3& p_B, double clearance) {
        const Vec2 w = su.toPlane(p_B, b.u, b.z, s.cth, s.sth);
        return std::max(0.0, su.surfaceHeight(w.x()) + clearance - w.y());
      };
      for (int i = 0; i < su.numCheckedLegs(); ++i) {
        const int leg = su.checkedLeg(i);
        const LegPoints& p = s.pts[leg];
        links += deficit(p.hip, zmin) + deficit(p.knee, zmin) + deficit(p.abad, zmin);
        if (!s.contact[leg]) {
          // A swinging foot stays above the surface; 1 mm of the 2 cm foot sphere is tolerated, and on the
          // coarse grid a clearance of 0.1 * tighten m is asked for from 30 ms after its lift-off ...
          const double lift = su.planar() && leg == su.lift_leg ? c.plan.T1 : c.plan.T2;
          // ... and back to none at the planned touchdown, where the feet reach the surface by construction.
          const double ramp = std::min({1.0, std::max(0.0, (s.t - lift) / 0.03), std::max(0.0, (c.plan.T3 - s.t) / 0.03)});
          feet += deficit(p.foot, su.robot.foot_radius - 0.001 + 0.1 * c.tighten * ramp);
        }
      }
      for (double sa : {-1.0, 1.0})
        for (double sz : {-1.0, 1.0}) corners += deficit(corner(su, sa * ha, sz * hz), zmin);
    }
    (*v)[0] = links;
    (*v)[1] = feet;
    (*v)[2] = corners;
  }
  static double trunkHalf(const TaskSetup& su) {
    return 0.5 * (su.kind == ModelKind::kFrontal ? su.robot.trunk_size.y() : su.robot.trunk_size.x());
  }
  static Vec3 corner(const TaskSetup& su, double a, double z) {
    return su.kind == ModelKind::kFrontal ? Vec3(0, a, z) : Vec3(a, 0, z);
  }
};

}  // namespace

std::unique_ptr<Constraint> makeJointHeightConstraint() { return std::make_unique<JointHeight>(); }

}  // namespace jump::planner
