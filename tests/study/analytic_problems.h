#pragma once
// Small analytic Problems for testing optimizers without the jump problem.
#include <atomic>
#include <cmath>
#include <string>
#include <vector>

#include "jump_planner/problem.h"

namespace jump::planner::testing {

// minimise sum x_i^2 subject to sum x_i >= 1 on [-2, 2]^n; optimum x_i = 1/n, f* = 1/n.
// Fitness in the priority style: infeasible -> beta + violation (tier 0), feasible -> objective.
class ConstrainedSphere final : public Problem {
 public:
  explicit ConstrainedSphere(int n, double beta = 1e3)
      : n_(n), beta_(beta), lower_(static_cast<size_t>(n), -2.0), upper_(static_cast<size_t>(n), 2.0) {}
  int dimension() const override { return n_; }
  const std::vector<double>& lowerBounds() const override { return lower_; }
  const std::vector<double>& upperBounds() const override { return upper_; }
  std::string name() const override { return "constrained_sphere_" + std::to_string(n_); }
  double optimum() const { return 1.0 / n_; }
  long calls() const { return calls_.load(); }

  Evaluation evaluate(const double* x) const override {
    ++calls_;
    double f = 0, s = 0;
    for (int i = 0; i < n_; ++i) {
      f += x[i] * x[i];
      s += x[i];
    }
    Evaluation e;
    e.energy = f;
    e.total_violation = std::max(0.0, 1.0 - s);
    e.feasible = e.total_violation == 0;
    e.worst_tier = e.feasible ? -1 : 0;
    e.fitness = e.feasible ? f : beta_ + e.total_violation;
    return e;
  }

 private:
  int n_;
  double beta_;
  std::vector<double> lower_, upper_;
  mutable std::atomic<long> calls_{0};
};

// Rosenbrock in n dimensions on [-2, 2]^n, unconstrained (always feasible), f* = 0 at (1, ..., 1).
class Rosenbrock final : public Problem {
 public:
  explicit Rosenbrock(int n) : n_(n), lower_(static_cast<size_t>(n), -2.0), upper_(static_cast<size_t>(n), 2.0) {}
  int dimension() const override { return n_; }
  const std::vector<double>& lowerBounds() const override { return lower_; }
  const std::vector<double>& upperBounds() const override { return upper_; }
  std::string name() const override { return "rosenbrock_" + std::to_string(n_); }
  Evaluation evaluate(const double* x) const override {
    double f = 0;
    for (int i = 0; i + 1 < n_; ++i) f += 100 * std::pow(x[i + 1] - x[i] * x[i], 2) + std::pow(1 - x[i], 2);
    Evaluation e;
    e.fitness = e.energy = f;
    e.feasible = true;
    return e;
  }

 private:
  int n_;
  std::vector<double> lower_, upper_;
};

}  // namespace jump::planner::testing
