#pragma once
// The planner's final check of a study run's best design: the jump problem's constraints on the 1 ms
// grid (config final_dt) as planJump reports them, next to the optimisation grid's verdict.
#include <optional>
#include <string>
#include <vector>

#include "jump_planner/problem.h"

namespace jump::planner {

struct FinalCheck {
  bool feasible = false;
  double energy_j = 0;
  std::vector<std::string> violated;  // constraint groups still violated, highest tier first
};

// nullopt when `problem` is not the planner's jump problem (e.g. an analytic test problem) or the design
// has the wrong size.
std::optional<FinalCheck> finalCheckOfDesign(const Problem& problem, const std::vector<double>& design);

}  // namespace jump::planner
