// planJump: the task's problem, its optimisation, the final check on the 1 ms grid, the trajectory and
// the RK4 re-simulation.
#include "jump_planner/plan.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "formulation/fitness.h"
#include "jump_planner/planner_config.h"
#include "formulation/jump_problem.h"
#include "formulation/plan_outputs.h"

namespace jump::planner {

long defaultBudget(const PlannerConfig& config, const JumpTask& task, bool warm_start) {
  const long budget = warm_start && config.warm_budget > 0 ? config.warm_budget : config.budget;
  const bool obstacle_task = task.num_obstacles > 0 || task.landing_height > 0;
  // Obstacle tasks of every planar family (sagittal and frontal), not the yaw spin.
  if (!(config.obstacle_swing && obstacle_task && task.family != JumpFamily::kYawSpin)) return budget;
  return std::max(1L, std::lround(static_cast<double>(budget) * config.obstacle_budget_factor));
}

namespace {

// `later` appended to `first` (its counts and times offset by first's): one result for both runs.
OptimizerResult appendRun(OptimizerResult first, const OptimizerResult& later) {
  const long n0 = first.evaluations;
  const double s0 = first.seconds;
  if (later.evaluations_to_first_feasible >= 0 && first.evaluations_to_first_feasible < 0) {
    first.evaluations_to_first_feasible = n0 + later.evaluations_to_first_feasible;
    first.seconds_to_first_feasible = s0 + later.seconds_to_first_feasible;
  }
  for (ConvergencePoint p : later.history) {
    if (!first.history.empty() && !(p.best_fitness < first.history.back().best_fitness)) continue;
    p.evaluations += n0;
    p.seconds += s0;
    first.history.push_back(p);
  }
  if (first.best_x.empty() || later.best.fitness < first.best.fitness) {
    first.best_x = later.best_x;
    first.best = later.best;
  }
  first.feasible_trail.insert(first.feasible_trail.end(), later.feasible_trail.begin(), later.feasible_trail.end());
  first.evaluations = n0 + later.evaluations;
  first.seconds = s0 + later.seconds;
  first.stop_reason = later.stop_reason;
  return first;
}

// A warm-started run that finds nothing feasible within `patience` evaluations hands the rest of
// `total_budget` to a cold run of the same seed: designs too far from the task cost `patience` evaluations.
OptimizerResult minimizeWarmOrCold(Optimizer& optimizer, const Problem& problem, const OptimizerSettings& settings,
                                   long patience, long total_budget) {
  if (settings.initial_designs.empty() || patience <= 0 || patience >= settings.max_evaluations)
    return optimizer.minimize(problem, settings);
  OptimizerSettings warm = settings;
  warm.feasible_patience = patience;
  OptimizerResult result = optimizer.minimize(problem, warm);
  if (result.stop_reason != "patience") return result;
  OptimizerSettings cold = settings;
  cold.initial_designs.clear();
  cold.max_evaluations = std::max(1L, total_budget - result.evaluations);
  return appendRun(std::move(result), optimizer.minimize(problem, cold));
}

// The optimiser's settings of a plan: budget, seed, threads, stops and the warm start's population.
OptimizerSettings optimizerSettings(const PlannerConfig& config, const JumpTask& task, const PlanOptions& options) {
  OptimizerSettings settings;
  const bool warm_start = !options.initial_designs.empty();
  settings.max_evaluations = options.budget > 0 ? options.budget : defaultBudget(config, task, warm_start);
  settings.seed = options.seed;
  settings.threads = options.threads;
  settings.stagnation_evaluations = config.stagnation;
  settings.progress = options.progress;
  settings.initial_designs = options.initial_designs;
  settings.warm_population = config.warm_population;
  settings.warm_seeded_fraction = config.warm_seeded_fraction;
  settings.warm_spread_min = config.warm_spread_min;
  settings.warm_spread_max = config.warm_spread_max;
  return settings;
}

}  // namespace

PlanResult planJump(const RobotModel& robot, std::shared_ptr<const PlannerConfig> config, const JumpTask& task,
                    const PlanOptions& options) {
  if (!config) throw std::invalid_argument("planJump: no planner config");
  if (options.budget < 0) throw std::invalid_argument("budget must be >= 0 evaluations");
  if (options.threads < 0) throw std::invalid_argument("threads must be >= 0");
  const std::string why = validateTask(task);
  if (!why.empty()) throw std::invalid_argument("invalid task: " + why);
  auto optimizer = makeOptimizer(options.solver.empty() ? config->default_solver : options.solver);
  JumpProblem problem(robot, config, task, options.fitness_mode);

  const OptimizerSettings settings = optimizerSettings(*config, task, options);
  PlanResult r;
  r.solver = optimizer->name();
  r.seed = options.seed;
  // Falling back cold, a plan of the default budget gets the cold default (a far warm start must not fail the plan).
  const long total_budget = options.budget > 0 ? options.budget : defaultBudget(*config, task, false);
  r.optimizer = minimizeWarmOrCold(*optimizer, problem, settings, config->warm_patience, total_budget);
  r.evaluations = r.optimizer.evaluations;
  r.seconds = r.optimizer.seconds;
  r.design = r.optimizer.best_x;
  if (r.design.size() != static_cast<size_t>(problem.dimension())) {
    r.violated = {"validity"};
    return r;
  }

  // The final answer on the fine grid (the optimisation ran on a coarser one). An optimum pressed against a
  // limit can fail there by a peak between coarse samples: then an earlier feasible best that passes.
  const double dt = config->final_dt;
  DetailedEvaluation fine, first;
  bool have_first = false;
  const FinalDesignChoice choice = chooseFinalDesign(r.optimizer, [&](const double* x) {
    fine = problem.evaluateDetailed(x, dt, dt);
    if (!have_first) {
      first = fine;  // best_x's evaluation: what is reported when nothing passes
      have_first = true;
    }
    return fine.score.feasible;
  });
  if (!choice.passed) fine = std::move(first);
  r.design = *choice.design;
  r.final_check_fallbacks = choice.fallbacks;
  r.feasible = fine.score.feasible;
  r.energy_j = fine.score.energy;
  r.violated = violatedGroups(*config, fine.violations);
  for (int i = kNumConstraintGroups - 1; i >= 0; --i) {
    const ConstraintGroup g = config->tiers[i];
    double sum = 0;
    for (double f : fine.violations[static_cast<int>(g)]) sum += f;
    r.group_violation.emplace_back(constraintGroupName(g), sum);
  }
  r.phase_durations = Vec3(fine.plan.d1, fine.plan.d2, fine.plan.d3);
  r.touchdown_position_W = bodyPosition(problem.setup(), fine.plan.s3);
  const Resimulation sim = resimulate(problem.setup(), fine.plan);
  r.landing_position_error_m = sim.landing_position_error_m;
  r.landing_orientation_error_rad = sim.landing_orientation_error_rad;
  if (r.feasible || (options.keep_infeasible_trajectory && fine.plan.ok))
    r.trajectory = buildTrajectory(problem.setup(), fine.plan);
  return r;
}

FinalDesignChoice chooseFinalDesign(const OptimizerResult& run, const std::function<bool(const double* x)>& passes) {
  FinalDesignChoice c;
  if (run.best_x.empty()) return c;
  c.design = &run.best_x;
  if ((c.passed = passes(run.best_x.data()))) return c;
  const auto& trail = run.feasible_trail;
  const int candidates = static_cast<int>(trail.size()) - 1;  // the last entry is best_x, already checked
  const int checks = std::min(candidates, kMaxFinalFallbacks);
  for (int k = 0; k < checks; ++k) {
    // Newest first; with more candidates than checks, evenly spread back to the first feasible design.
    const int idx = candidates - 1 - static_cast<int>(static_cast<long>(k) * candidates / checks);
    ++c.fallbacks;
    if (passes(trail[idx].data())) {
      c.design = &trail[idx];
      c.passed = true;
      return c;
    }
  }
  return c;
}

LibraryEntry PlanResult::toLibraryEntry(const JumpTask& task, const std::string& id, const std::string& file) const {
  LibraryEntry e;
  e.id = id;
  e.task = task;
  e.file = file;
  e.feasible = feasible;
  e.violated = violated;
  e.rpy_d = task.targetRpy();
  e.optimal_energy_cost = energy_j;
  e.optimal_design = design;
  e.optimal_3phase_time = phase_durations;
  e.solver = solver;
  e.seed = seed;
  e.evaluations = evaluations;
  e.seconds = seconds;
  e.pos_d = touchdown_position_W;
  return e;
}

}  // namespace jump::planner
