#pragma once
// From the constraint groups' violations and the energy to one scalar, by fitness mode (plan.h):
// priority = paper Eq. 13 / Algorithm 2 with k_ij = i * max(j) + j (i = tier in the configured order,
// max(j) = kConstraintsPerGroup), flat penalty, or Deb's feasibility rules as a scalar.
#include <string>
#include <vector>

#include "constraints/constraints.h"
#include "jump_planner/problem.h"

namespace jump::planner {

// A violation counts when above this (numerical noise of exact-by-construction constraints).
constexpr double kViolationTolerance = 1e-9;

// The priority term of a raw violation f >= 0 is 10^k (beta + squash(f)) with squash monotone and below
// 7 beta, so that one violation of tier k always outweighs any set of lower ones (sum < 10^k beta).
double squashViolation(double f, double beta);
Evaluation scoreViolations(const PlannerConfig& cfg, FitnessMode mode, const AllViolations& v, double energy);
// Names of the violated groups, highest tier first.
std::vector<std::string> violatedGroups(const PlannerConfig& cfg, const AllViolations& v);

}  // namespace jump::planner
