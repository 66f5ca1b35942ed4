#include "constraints/constraints.h"

#include "jump/joint_energy.h"

namespace jump::planner {

std::vector<std::unique_ptr<Constraint>> makeAllConstraints() {
  std::vector<std::unique_ptr<Constraint>> v;
  v.push_back(makeContactForceConstraint());
  v.push_back(makeFrictionConeConstraint());
  v.push_back(makeJointAngleConstraint());
  v.push_back(makeJointSpeedConstraint());
  v.push_back(makeJointTorqueConstraint());
  v.push_back(makeJointHeightConstraint());
  v.push_back(makeObstacleConstraint());
  v.push_back(makeValidityConstraint());
  v.push_back(makeLegClearanceConstraint());
  return v;
}

AllViolations evaluateConstraints(const std::vector<std::unique_ptr<Constraint>>& set, const ConstraintContext& ctx) {
  AllViolations all{};
  for (const auto& c : set) c->evaluate(ctx, &all[static_cast<int>(c->group())]);
  return all;
}

double jointEnergy(const TaskSetup& setup, const std::vector<Sample>& samples) {
  (void)setup;
  auto power = [&](std::size_t k) {
    const Sample& s = samples[k];
    double p = 0;
    for (int leg = 0; leg < kNumLegs; ++leg) p += (s.tau[leg].cwiseProduct(s.qd[leg])).cwiseAbs().sum();
    return p;
  };
  return trapezoidEnergy(samples.size(), [&](std::size_t k) { return samples[k].t; }, power);
}

}  // namespace jump::planner
