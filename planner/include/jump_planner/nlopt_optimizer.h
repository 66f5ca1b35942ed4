#pragma once
// NLopt 2.7.1 global solvers behind the Optimizer interface (docs/solver-comparison.md).
#include <memory>
#include <string>
#include <vector>

#include "jump_planner/optimizer.h"

namespace jump::planner {
// nullptr when `name` is not an NLopt solver name of ours ("nlopt_isres", ...).
std::unique_ptr<Optimizer> makeNloptOptimizer(const std::string& name);
std::vector<std::string> nloptOptimizerNames();
}  // namespace jump::planner
