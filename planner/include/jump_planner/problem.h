#pragma once
// A black-box minimisation problem as the optimisers see it: box bounds and a thread-safe fitness.
#include <string>
#include <vector>

namespace jump::planner {

struct Evaluation {
  double fitness = 0;   // what the optimiser minimises (mode-dependent, see fitness.h)
  bool feasible = false;
  int worst_tier = -1;  // highest-priority violated group (-1 when feasible)
  double energy = 0;    // J, energy of the rollout (meaningful when feasible)
  double total_violation = 0;  // sum of normalised violations (for Deb's rules / flat penalty)
};

class Problem {
 public:
  virtual ~Problem() = default;
  virtual int dimension() const = 0;
  virtual const std::vector<double>& lowerBounds() const = 0;
  virtual const std::vector<double>& upperBounds() const = 0;
  // Must be safe to call concurrently from several threads (no shared mutable state).
  virtual Evaluation evaluate(const double* x) const = 0;
  virtual std::string name() const = 0;
};

}  // namespace jump::planner
