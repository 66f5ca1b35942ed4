#include "formulation/fitness.h"

#include <array>
#include <cmath>

namespace jump::planner {

double squashViolation(double f, double beta) { return 7.0 * beta * f / (f + beta); }

namespace {
// 10^k for every k_ij, computed once by libm's pow at run time (a per-evaluation pow call otherwise; the
// compiler's constant folding, correctly rounded, need not match libm).
const std::array<double, kNumConstraintGroups * kConstraintsPerGroup>& powersOfTen() {
  static const auto table = [] {
    std::array<double, kNumConstraintGroups * kConstraintsPerGroup> t{};
    for (int k = 0; k < static_cast<int>(t.size()); ++k) {
      volatile int exponent = k;
      t[k] = std::pow(10.0, exponent);
    }
    return t;
  }();
  return table;
}
}  // namespace

Evaluation scoreViolations(const PlannerConfig& cfg, FitnessMode mode, const AllViolations& v, double energy) {
  const auto& pow10 = powersOfTen();
  Evaluation e;
  e.energy = energy;
  double priority = 0, flat = 0, total = 0;
  int worst = -1;
  for (int g = 0; g < kNumConstraintGroups; ++g) {
    const int tier = cfg.tier_of[g];
    for (int j = 0; j < kConstraintsPerGroup; ++j) {
      const double f = std::isfinite(v[g][j]) ? v[g][j] : 1e12;
      if (f <= kViolationTolerance) continue;
      const int k = tier * kConstraintsPerGroup + j;  // k_ij = i max(j) + j
      priority += pow10[k] * (cfg.beta + squashViolation(f, cfg.beta));
      flat += cfg.flat_weights[g] * f;
      total += f;
      worst = std::max(worst, tier);
    }
  }
  e.feasible = worst < 0;
  e.worst_tier = worst;
  e.total_violation = total;
  if (e.feasible) {
    e.fitness = energy;  // Psi = 1: energy optimisation (Eq. 13)
  } else {
    switch (mode) {
      case FitnessMode::kPriority: e.fitness = priority; break;
      case FitnessMode::kFlatPenalty: e.fitness = cfg.beta + flat; break;
      case FitnessMode::kFeasibilityRules: e.fitness = cfg.beta + total; break;
    }
  }
  return e;
}

std::vector<std::string> violatedGroups(const PlannerConfig& cfg, const AllViolations& v) {
  std::vector<std::string> out;
  for (int i = kNumConstraintGroups - 1; i >= 0; --i) {
    const ConstraintGroup g = cfg.tiers[i];
    for (double f : v[static_cast<int>(g)])
      if (!(f <= kViolationTolerance)) {
        out.push_back(constraintGroupName(g));
        break;
      }
  }
  return out;
}

}  // namespace jump::planner
