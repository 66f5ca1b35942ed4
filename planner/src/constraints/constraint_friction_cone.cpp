// Group friction_cone (paper III-C): |f_t| <= mu_plan f_z on every stance foot, in the linear form so that
// a force ramping to zero stays well defined; mu_plan sits below the real mu (docs/simulation.md, contact model).
#include <algorithm>

#include "constraints/constraints.h"

namespace jump::planner {
namespace {

class FrictionCone : public Constraint {
 public:
  ConstraintGroup group() const override { return ConstraintGroup::kFrictionCone; }
  void evaluate(const ConstraintContext& c, GroupViolations* v) const override {
    const double mu = c.setup.config->mu_plan * (1.0 - c.tighten), weight = c.setup.mass * c.setup.gravity;
    double sum = (*v)[0];  // in a register, added to in the same order as into *v
    for (const Sample& s : c.samples)
      for (int leg = 0; leg < kNumLegs; ++leg) {
        if (!s.contact[leg]) continue;
        const Vec3& f = s.force_W[leg];
        sum += std::max(0.0, f.head<2>().norm() - mu * f.z()) / weight;
      }
    (*v)[0] = sum;
  }
};

}  // namespace

std::unique_ptr<Constraint> makeFrictionConeConstraint() { return std::make_unique<FrictionCone>(); }

}  // namespace jump::planner
