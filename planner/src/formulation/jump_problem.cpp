#include "formulation/jump_problem.h"

#include <algorithm>
#include <cmath>

#include "jump_planner/plan.h"

namespace jump::planner {

JumpProblem::JumpProblem(const RobotModel& robot, std::shared_ptr<const PlannerConfig> config, const JumpTask& task,
                         FitnessMode mode)
    : config_(std::move(config)), setup_(robot, *config_, task), mode_(mode), constraints_(makeAllConstraints()) {}

std::string JumpProblem::name() const { return describeTask(setup_.task); }

Evaluation JumpProblem::evaluate(const double* x) const {
  // Per-thread scratch: evaluate() runs concurrently and must not allocate in steady state.
  thread_local DecodedPlan plan;
  thread_local std::vector<Sample> samples;
  thread_local std::vector<double> times;
  thread_local std::vector<double> xc;
  xc.assign(x, x + setup_.layout.dim);
  for (int i = 0; i < setup_.layout.dim; ++i)
    xc[i] = std::min(setup_.upper[i], std::max(setup_.lower[i], std::isfinite(xc[i]) ? xc[i] : setup_.lower[i]));
  decodeDesign(setup_, xc.data(), &plan);
  sampleTimes(plan, setup_.stance_dt, config_->flight_dt, &times);
  rollout(setup_, plan, times, &samples);
  const ConstraintContext ctx{setup_, plan, samples, config_->coarse_tightening};
  const AllViolations v = evaluateConstraints(constraints_, ctx);
  return scoreViolations(*config_, mode_, v, jointEnergy(setup_, samples));
}

DetailedEvaluation JumpProblem::evaluateDetailed(const double* x, double stance_dt, double flight_dt) const {
  DetailedEvaluation d;
  decodeDesign(setup_, x, &d.plan, 4 * config_->flight_rotation_intervals);
  rollout(setup_, d.plan, sampleTimes(d.plan, stance_dt, flight_dt), &d.samples);
  const ConstraintContext ctx{setup_, d.plan, d.samples};
  d.violations = evaluateConstraints(constraints_, ctx);
  d.score = scoreViolations(*config_, mode_, d.violations, jointEnergy(setup_, d.samples));
  return d;
}

std::unique_ptr<Problem> makeJumpProblem(const RobotModel& robot, std::shared_ptr<const PlannerConfig> config,
                                         const JumpTask& task, FitnessMode mode) {
  if (!config) throw std::invalid_argument("makeJumpProblem: no planner config");
  return std::make_unique<JumpProblem>(robot, std::move(config), task, mode);
}

}  // namespace jump::planner
