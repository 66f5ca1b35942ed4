// Group contact_force (paper III-C): f_z > f_zmin on every stance foot, fading to 0 over f_zmin_fade
// before the foot's planned lift-off (forces are ramped to zero by construction); j = 1: force rate.
#include <algorithm>

#include "constraints/constraints.h"

namespace jump::planner {
namespace {

class ContactForce : public Constraint {
 public:
  ConstraintGroup group() const override { return ConstraintGroup::kContactForce; }
  void evaluate(const ConstraintContext& c, GroupViolations* v) const override {
    const PlannerConfig& cfg = *c.setup.config;
    const double weight = c.setup.mass * c.setup.gravity;
    // The sums in registers (added to in the same order as into *v).
    double force = (*v)[0], rate = (*v)[1];
    for (const Sample& s : c.samples) {
      for (int leg = 0; leg < kNumLegs; ++leg) {
        if (!s.contact[leg]) continue;
        const bool lifts_at_T1 = c.setup.lifts_at_T1[leg];
        const double to_liftoff = (lifts_at_T1 ? c.plan.T1 : c.plan.T2) - s.t;
        // On the coarse grid 100 * tighten N more (3 N): dips between its samples stay above f_zmin.
        const double fz_floor = cfg.f_zmin + 100.0 * c.tighten;
        const double fmin = fz_floor * (cfg.f_zmin_fade > 0 ? std::min(1.0, to_liftoff / cfg.f_zmin_fade) : 1.0);
        force += std::max(0.0, fmin - s.force_W[leg].z()) / weight;
      }
      rate += std::max(0.0, s.force_rate - cfg.max_force_rate) / cfg.max_force_rate;
    }
    (*v)[0] = force;
    (*v)[1] = rate;
  }
};

}  // namespace

std::unique_ptr<Constraint> makeContactForceConstraint() { return std::make_unique<ContactForce>(); }

}  // namespace jump::planner
