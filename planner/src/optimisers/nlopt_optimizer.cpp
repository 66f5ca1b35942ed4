// NLopt 2.7.1 global solvers behind the Optimizer interface, on exactly the planner's Problem
// (docs/solver-comparison.md).
//
// Two formulations:
//  - fitness:     NLopt minimises Problem::evaluate(x).fitness, the same scalar the DE variants see
//                 (priority hierarchy, flat penalty or feasibility rules, chosen by the Problem's mode).
//  - constrained: NLopt minimises the energy subject to one inequality constraint
//                 total_violation(x) <= 0 (ISRES's native constraint handling, AUGLAG's penalty).
// Whatever the solver minimises internally, the run is recorded the same way as the DE optimizers:
// best-so-far by the Problem's fitness, first feasible evaluation and second, one history point per
// improvement.
//
// Randomness: nlopt::srand(seed) at the start of every run. NLopt's Mersenne Twister state is
// thread_local in this build (the library's TLS segment is the 2.5 kB MT19937 state), so runs on
// different threads do not disturb each other; a run itself is single-threaded (settings.threads is
// ignored) and therefore independent of the thread count.
#include "jump_planner/nlopt_optimizer.h"

#include <nlopt.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstring>
#include <limits>
#include <random>
#include <stdexcept>

namespace jump::planner {
namespace {

constexpr unsigned kAgsMaxDimension = 10;  // NLopt docs; checked on 2.7.1: n = 10 runs, n = 11 is refused

enum class Formulation { kFitness, kConstrained };

struct NloptSolverSpec {
  const char* name;
  nlopt::algorithm algorithm;
  bool has_subsidiary;             // MLSL's local solver or AUGLAG's subsidiary global solver
  nlopt::algorithm subsidiary;
  Formulation formulation;
};

// The one table of our NLopt solver names.
const NloptSolverSpec kSolvers[] = {
    {"nlopt_isres", nlopt::GN_ISRES, false, nlopt::GN_ISRES, Formulation::kFitness},
    {"nlopt_isres_con", nlopt::GN_ISRES, false, nlopt::GN_ISRES, Formulation::kConstrained},
    {"nlopt_esch", nlopt::GN_ESCH, false, nlopt::GN_ESCH, Formulation::kFitness},
    {"nlopt_crs2_lm", nlopt::GN_CRS2_LM, false, nlopt::GN_CRS2_LM, Formulation::kFitness},
    {"nlopt_direct_l", nlopt::GN_DIRECT_L, false, nlopt::GN_DIRECT_L, Formulation::kFitness},
    {"nlopt_direct_l_rand", nlopt::GN_DIRECT_L_RAND, false, nlopt::GN_DIRECT_L_RAND, Formulation::kFitness},
    {"nlopt_mlsl_lds", nlopt::GN_MLSL_LDS, true, nlopt::LN_SBPLX, Formulation::kFitness},
    {"nlopt_auglag_isres", nlopt::AUGLAG, true, nlopt::GN_ISRES, Formulation::kConstrained},
    {"nlopt_ags", nlopt::GN_AGS, false, nlopt::GN_AGS, Formulation::kFitness},
};

// Counts evaluations and records the run the same way as the DE optimizers.
class RunRecorder {
 public:
  RunRecorder(const Problem& problem, const OptimizerSettings& settings)
      : problem_(problem), settings_(settings), start_(std::chrono::steady_clock::now()),
        last_x_(static_cast<size_t>(problem.dimension()), std::numeric_limits<double>::quiet_NaN()) {}

  // Every objective call is one evaluation, counted against the budget (as the DE counts every trial),
  // even when a solver asks for the same point twice.
  const Evaluation& evaluate(const double* x) {
    if (result_.evaluations >= settings_.max_evaluations) {
      stop_reason_ = "budget";
      throw nlopt::forced_stop();
    }
    try {
      last_ = problem_.evaluate(x);
    } catch (const std::exception& e) {
      // NLopt's C++ wrapper would turn this into a bare "nlopt failure": keep the message.
      stop_reason_ = std::string("error: ") + e.what();
      throw nlopt::forced_stop();
    }
    std::copy(x, x + last_x_.size(), last_x_.begin());
    have_last_ = true;
    ++result_.evaluations;
    record(x, last_);
    return last_;
  }

  // The constraint callback: NLopt asks for it at the point it just evaluated the objective at, so the
  // cached evaluation answers without a second rollout; any other point is evaluated (and counted).
  const Evaluation& evaluateForConstraint(const double* x) {
    if (have_last_ && std::equal(x, x + last_x_.size(), last_x_.begin())) return last_;
    return evaluate(x);
  }

  OptimizerResult finish(const std::string& stop_reason) {
    result_.seconds = elapsedSeconds();
    result_.stop_reason = stop_reason_.empty() ? stop_reason : stop_reason_;
    return result_;
  }

 private:
  double elapsedSeconds() const {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  }

  void record(const double* x, const Evaluation& e) {
    if (e.feasible && result_.evaluations_to_first_feasible < 0) {
      result_.evaluations_to_first_feasible = result_.evaluations;
      result_.seconds_to_first_feasible = elapsedSeconds();
    }
    const bool improved = result_.best_x.empty() || e.fitness < result_.best.fitness;
    if (improved) {
      result_.best = e;
      result_.best_x.assign(x, x + last_x_.size());
      last_improvement_ = result_.evaluations;
      ConvergencePoint p{result_.evaluations, e.fitness, e.worst_tier, elapsedSeconds()};
      result_.history.push_back(p);
      if (e.feasible) result_.feasible_trail.push_back(result_.best_x);
      if (settings_.progress) settings_.progress(p);
      if (e.fitness <= settings_.target_fitness) {
        stop_reason_ = "target";
        throw nlopt::forced_stop();
      }
    } else if (settings_.stagnation_evaluations > 0 &&
               result_.evaluations - last_improvement_ >= settings_.stagnation_evaluations) {
      stop_reason_ = "stagnation";
      throw nlopt::forced_stop();
    }
  }

  const Problem& problem_;
  const OptimizerSettings& settings_;
  std::chrono::steady_clock::time_point start_;
  std::vector<double> last_x_;
  Evaluation last_;
  bool have_last_ = false;
  long last_improvement_ = 0;
  std::string stop_reason_;
  OptimizerResult result_;
};

double fitnessObjective(unsigned, const double* x, double*, void* data) {
  return static_cast<RunRecorder*>(data)->evaluate(x).fitness;
}
double energyObjective(unsigned, const double* x, double*, void* data) {
  return static_cast<RunRecorder*>(data)->evaluate(x).energy;
}
double violationConstraint(unsigned, const double* x, double*, void* data) {
  return static_cast<RunRecorder*>(data)->evaluateForConstraint(x).total_violation;
}

std::string resultName(nlopt::result r) {
  switch (r) {
    case nlopt::MAXEVAL_REACHED: return "budget";
    case nlopt::STOPVAL_REACHED: return "target";
    case nlopt::FTOL_REACHED: return "ftol";
    case nlopt::XTOL_REACHED: return "xtol";
    case nlopt::MAXTIME_REACHED: return "maxtime";
    case nlopt::SUCCESS: return "success";
    default: return "nlopt result " + std::to_string(static_cast<int>(r));
  }
}

class NloptOptimizer final : public Optimizer {
 public:
  explicit NloptOptimizer(const NloptSolverSpec& spec) : spec_(spec) {}
  std::string name() const override { return spec_.name; }

  OptimizerResult minimize(const Problem& problem, const OptimizerSettings& settings) override {
    if (settings.max_evaluations <= 0)
      throw std::invalid_argument(std::string(spec_.name) + ": max_evaluations must be > 0");
    const unsigned n = static_cast<unsigned>(problem.dimension());
    RunRecorder recorder(problem, settings);

    nlopt::srand(settings.seed);
    nlopt::opt opt(spec_.algorithm, n);
    opt.set_lower_bounds(problem.lowerBounds());
    opt.set_upper_bounds(problem.upperBounds());
    opt.set_maxeval(static_cast<int>(std::min<long>(settings.max_evaluations, std::numeric_limits<int>::max())));
    if (spec_.has_subsidiary) opt.set_local_optimizer(subsidiary(problem, settings));
    if (spec_.formulation == Formulation::kConstrained) {
      opt.set_min_objective(energyObjective, &recorder);
      opt.add_inequality_constraint(violationConstraint, &recorder, 0.0);
    } else {
      opt.set_min_objective(fitnessObjective, &recorder);
    }

    std::vector<double> x = startPoint(problem, settings.seed);
    double f = 0;
    try {
      return recorder.finish(resultName(opt.optimize(x, f)));
    } catch (const nlopt::forced_stop&) {
      return recorder.finish("forced stop");
    } catch (const nlopt::roundoff_limited&) {
      return recorder.finish("roundoff limited");
    } catch (const std::invalid_argument& e) {
      // NLopt refuses the problem (GN_AGS with n > 10): a row in the study, not a crash.
      if (spec_.algorithm == nlopt::GN_AGS && n > kAgsMaxDimension)
        return recorder.finish("not applicable: NLopt's GN_AGS handles at most " + std::to_string(kAgsMaxDimension) +
                               " dimensions, this problem has " + std::to_string(n) + " (NLopt: " + e.what() + ")");
      return recorder.finish(std::string("not applicable: ") + e.what());
    } catch (const std::runtime_error& e) {
      return recorder.finish(std::string("failure: ") + e.what());
    }
  }

 private:
  // MLSL's local solver / AUGLAG's subsidiary solver, with its own stopping rules.
  nlopt::opt subsidiary(const Problem& problem, const OptimizerSettings& settings) const {
    nlopt::opt sub(spec_.subsidiary, static_cast<unsigned>(problem.dimension()));
    if (spec_.algorithm == nlopt::AUGLAG) {
      sub.set_lower_bounds(problem.lowerBounds());
      sub.set_upper_bounds(problem.upperBounds());
      // Each subproblem gets a fifth of the budget; AUGLAG caps it by what is left.
      sub.set_maxeval(static_cast<int>(std::max<long>(100, settings.max_evaluations / 5)));
    } else {
      // MLSL's local searches: converge or give up after a twentieth of the budget (at least 20 (n + 1)
      // evaluations), so that a run makes ~20 or more starts instead of polishing one basin.
      sub.set_ftol_rel(1e-8);
      sub.set_xtol_rel(1e-6);
      sub.set_maxeval(static_cast<int>(std::max<long>(20L * (problem.dimension() + 1), settings.max_evaluations / 20)));
    }
    return sub;
  }

  static std::vector<double> startPoint(const Problem& problem, uint64_t seed) {
    std::mt19937_64 rng(seed);
    std::vector<double> x(static_cast<size_t>(problem.dimension()));
    for (size_t i = 0; i < x.size(); ++i) {
      std::uniform_real_distribution<double> u(problem.lowerBounds()[i], problem.upperBounds()[i]);
      x[i] = u(rng);
    }
    return x;
  }

  NloptSolverSpec spec_;
};

}  // namespace

std::unique_ptr<Optimizer> makeNloptOptimizer(const std::string& name) {
  for (const auto& spec : kSolvers)
    if (name == spec.name) return std::make_unique<NloptOptimizer>(spec);
  return nullptr;
}

std::vector<std::string> nloptOptimizerNames() {
  std::vector<std::string> names;
  for (const auto& spec : kSolvers) names.emplace_back(spec.name);
  return names;
}

}  // namespace jump::planner
