#pragma once
// The jump task as a black-box Problem (problem.h) plus the detailed evaluation planJump reports from.
#include <memory>
#include <vector>

#include "constraints/constraints.h"
#include "formulation/fitness.h"
#include "formulation/jump_model.h"
#include "jump_planner/problem.h"

namespace jump::planner {

struct DetailedEvaluation {
  DecodedPlan plan;
  std::vector<Sample> samples;
  AllViolations violations{};
  Evaluation score;
};

class JumpProblem : public Problem {
 public:
  JumpProblem(const RobotModel& robot, std::shared_ptr<const PlannerConfig> config, const JumpTask& task,
              FitnessMode mode);
  int dimension() const override { return setup_.layout.dim; }
  const std::vector<double>& lowerBounds() const override { return setup_.lower; }
  const std::vector<double>& upperBounds() const override { return setup_.upper; }
  Evaluation evaluate(const double* x) const override;
  std::string name() const override;

  // Evaluation on a chosen grid, keeping everything (final check at 1 ms, trajectory building).
  DetailedEvaluation evaluateDetailed(const double* x, double stance_dt, double flight_dt) const;
  const TaskSetup& setup() const { return setup_; }
  const PlannerConfig& config() const { return *config_; }
  FitnessMode mode() const { return mode_; }

 private:
  std::shared_ptr<const PlannerConfig> config_;
  TaskSetup setup_;
  FitnessMode mode_;
  std::vector<std::unique_ptr<Constraint>> constraints_;
};

}  // namespace jump::planner
