#pragma once
// Optimiser interface shared by the hand-written DE variants and the NLopt adapters. A run is
// reproducible from its seed whatever the thread count.
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "jump_planner/problem.h"

namespace jump::planner {

struct ConvergencePoint {
  long evaluations = 0;
  double best_fitness = 0;
  int best_tier = -1;
  double seconds = 0;
};

struct OptimizerSettings {
  long max_evaluations = 60000;
  double target_fitness = -1e300;      // stop when best fitness <= target
  long stagnation_evaluations = 0;     // stop after this many evaluations without improvement (0 = off)
  long feasible_patience = 0;          // DE variants: stop ("patience") when nothing is feasible after this many (0 = off)
  uint64_t seed = 1;
  int threads = 0;                     // 0 = all hardware threads
  std::function<void(const ConvergencePoint&)> progress;  // optional, called once per generation
  // Warm start (DE variants): these designs replace the first individuals of the initial population (clamped
  // into the bounds; designs of another dimension are ignored), the next ones up to warm_seeded_fraction of
  // the population are scattered about them. NLopt's solvers ignore them.
  std::vector<std::vector<double>> initial_designs;
  // The warm-started population (used only with initial_designs): its size (0 = the solver's rule), the part of
  // it seeded from the designs (the rest uniform random), and the range of the scatter radius about them
  // (fraction of each bound range; each scattered individual draws its radius log-uniformly from it).
  int warm_population = 0;
  double warm_seeded_fraction = 0.5;
  double warm_spread_min = 0.05, warm_spread_max = 0.05;
};

struct OptimizerResult {
  std::vector<double> best_x;
  Evaluation best;
  long evaluations = 0;
  double seconds = 0;
  long evaluations_to_first_feasible = -1;  // -1: never feasible
  double seconds_to_first_feasible = -1;
  std::vector<ConvergencePoint> history;   // one point per improvement of the best
  // The best design at every improvement while feasible (on the optimisation's grid), oldest first; the last
  // one is best_x. planJump falls back along it when best_x fails the final check on the fine grid.
  std::vector<std::vector<double>> feasible_trail;
  std::string stop_reason;                 // "budget", "target", "stagnation", "patience", or a solver's message
};

class Optimizer {
 public:
  virtual ~Optimizer() = default;
  virtual std::string name() const = 0;
  virtual OptimizerResult minimize(const Problem& problem, const OptimizerSettings& settings) = 0;
};

// Known names: "de" (paper Algorithm 1, DE/rand/1/bin), "sade", "lshade", "jso" and the NLopt ones
// ("nlopt_isres", "nlopt_esch", ...; see docs/solver-comparison.md). Throws std::invalid_argument with
// the list of known names for an unknown one.
std::unique_ptr<Optimizer> makeOptimizer(const std::string& name);
std::vector<std::string> optimizerNames();

}  // namespace jump::planner
