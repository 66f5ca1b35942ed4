// Group validity (ours, top tier; docs/formulation.md): without it DE games the fitness with impossible
// states. j = 0: the GRF solve's residual (the plan does not reach its own boundary states); j = 1: leg
// reach (a stance foot out of the leg's workspace, or a stance leg along the body: ab/ad singular) and absurd
// postures (a joint more than kAbsurdAngle beyond its limit, the CoM inside the ground: DE otherwise found
// side flips that "satisfy" contact and friction with the trunk rolled through the floor on legs bent over
// the back); j = 2: absurd speeds (body, rotation, joints far above their limits).
#include <algorithm>
#include <cmath>

#include "constraints/constraints.h"

namespace jump::planner {
namespace {

constexpr double kAbsurdAngle = 0.5;   // rad beyond a joint limit
constexpr double kMinComHeight = 0.05;  // m, CoM above the local surface

class Validity : public Constraint {
 public:
  ConstraintGroup group() const override { return ConstraintGroup::kValidity; }
  void evaluate(const ConstraintContext& c, GroupViolations* v) const override {
    const PlannerConfig& cfg = *c.setup.config;
    const RobotModel& r = c.setup.robot;
    // The sums in registers (added to in the same order as into *v).
    double decode = (*v)[0], reach = (*v)[1], speeds = (*v)[2];
    if (!c.plan.ok || c.plan.residual > 1e-6) decode += std::min(1e3, 1.0 + c.plan.residual);
    for (const Sample& s : c.samples) {
      reach += s.reach_excess * 10.0;
      // Ab/ad singularity: the stance leg along the body (6 cm, 3 mm more on the coarse grid).
      reach += 10.0 * std::max(0.0, 0.06 + 0.1 * c.tighten - s.min_leg_drop);
      reach += std::max(0.0, c.setup.surfaceHeight(s.body.u) + kMinComHeight - s.body.z);
      const double speed = std::sqrt(s.body.du * s.body.du + s.body.dz * s.body.dz);
      speeds += std::max(0.0, speed - cfg.max_body_speed) + std::max(0.0, std::abs(s.body.dtheta) - cfg.max_body_rate);
      for (int i = 0; i < c.setup.numCheckedLegs(); ++i) {
        const int leg = c.setup.checkedLeg(i);
        for (int j = 0; j < kJointsPerLeg; ++j) {
          // max(0, excess) / qd_max, added only when positive (adding +0 leaves the sum as it is).
          const double excess = std::abs(s.qd[leg][j]) - cfg.absurd_joint_speed_factor * r.qd_max[j];
          if (excess > 0.0) speeds += excess / r.qd_max[j];
          const double q = j == kAbad ? sideSign(leg) * s.q[leg][j] : s.q[leg][j];
          reach += std::max({0.0, q - (r.q_max[j] + kAbsurdAngle), (r.q_min[j] - kAbsurdAngle) - q});
        }
      }
      if (!std::isfinite(s.body.z) || !std::isfinite(s.body.theta)) decode += 1e3;
    }
    (*v)[0] = decode;
    (*v)[1] = reach;
    (*v)[2] = speeds;
  }
};

}  // namespace

std::unique_ptr<Constraint> makeValidityConstraint() { return std::make_unique<Validity>(); }

}  // namespace jump::planner
