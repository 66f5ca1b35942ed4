// Final 1 ms check of a design, the way planJump does it (plan.cpp), for the solver study.
#include "jump_planner/study_final_check.h"

#include "formulation/fitness.h"
#include "jump_planner/planner_config.h"
#include "formulation/jump_problem.h"

namespace jump::planner {

std::optional<FinalCheck> finalCheckOfDesign(const Problem& problem, const std::vector<double>& design) {
  const auto* jump = dynamic_cast<const JumpProblem*>(&problem);
  if (!jump || design.size() != static_cast<size_t>(jump->dimension())) return std::nullopt;
  const double dt = jump->config().final_dt;
  const DetailedEvaluation fine = jump->evaluateDetailed(design.data(), dt, dt);
  FinalCheck c;
  c.feasible = fine.score.feasible;
  c.energy_j = fine.score.energy;
  c.violated = violatedGroups(jump->config(), fine.violations);
  return c;
}

}  // namespace jump::planner
