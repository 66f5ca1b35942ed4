#pragma once
// Running a solver study: every (task, fitness mode, solver, seed) combination at one evaluation budget.
// Runs are independent and run in parallel (one run per worker thread, each single-threaded), so every
// run is reproducible from its seed whatever the worker count.
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "jump_planner/optimizer.h"
#include "jump_planner/problem.h"
#include "jump_planner/study_suite.h"

namespace jump::planner {

// One study arm: an optimizer on the problem under one fitness mode.
struct StudyArm {
  std::string solver;  // optimizer name
  std::string mode;    // fitness mode name
};
// Every solver under every mode, solver-major.
std::vector<StudyArm> crossArms(const std::vector<std::string>& solvers, const std::vector<std::string>& modes);
// "lshade:flat" -> {lshade, flat}; "lshade" -> {lshade, default_mode}.
StudyArm parseArm(const std::string& text, const std::string& default_mode);

struct StudyPlan {
  std::vector<StudyTask> tasks;
  std::vector<StudyArm> arms;
  int seeds = 1;                        // seeds first_seed .. first_seed + seeds - 1, the same for every arm
  uint64_t first_seed = 1;
  long budget = 1000;                   // evaluations per run
  int workers = 1;                      // runs in parallel
  // A cluster job array or a later run splits the matrix: shard k of n (0-based) takes the runs whose
  // index in the seed, task, arm order is k mod n; runs that `skip` names (already done: a resumed study)
  // are left out. Neither changes any run's result.
  int shard_index = 0, shard_count = 1;
  std::function<bool(const std::string& task, const StudyArm& arm, uint64_t seed)> skip;
};

struct StudyRun {
  std::string task;
  std::string family;
  std::string solver;
  std::string mode;
  uint64_t seed = 0;
  int dimension = 0;  // of the task's design vector
  OptimizerResult result;
  double cpu_seconds = 0;  // CPU time of the run's thread (the wall seconds in `result` suffer from load)
  // The planner's final check (study_final_check.h) of the best design (-1: not checked / not a jump
  // problem), and evaluations / wall seconds until the best-so-far design first passed it (-1: never).
  int final_feasible = -1;
  double final_energy_j = 0;
  long evals_to_first_final_feasible = -1;
  double seconds_to_first_final_feasible = -1;
  bool notApplicable() const;  // the solver refused the problem (GN_AGS with n > 10)
};

// Builds the problem of a task under a fitness mode; called once per (task, mode), the problem is then
// shared by the workers (Problem::evaluate is thread-safe).
using StudyProblemFactory = std::function<std::unique_ptr<Problem>(const StudyTask&, const std::string& mode)>;
using StudyOptimizerFactory = std::function<std::unique_ptr<Optimizer>(const std::string& name)>;
// A final check of a design (true = passes, *energy_j its energy); nullopt = not checkable. Called on
// every improvement of a run's best-so-far until it passes, and on the run's best design.
using StudyFinalCheck = std::function<std::optional<bool>(const Problem& problem, const double* x, double* energy_j)>;
// Called after each finished run (from a worker thread, serialised), with the count done so far.
using StudyRunDone = std::function<void(const StudyRun&, size_t done, size_t total)>;

// Runs in the order seed, task, arm (results in that order), restricted to the plan's shard and without
// the skipped runs.
// Throws std::invalid_argument for an empty plan or an unknown solver (before running anything). A run
// that throws is recorded with stop_reason "error: ..." and the study goes on.
std::vector<StudyRun> runStudy(const StudyPlan& plan, const StudyProblemFactory& makeProblem,
                               const StudyOptimizerFactory& makeOptimizer, const StudyRunDone& onRunDone = {},
                               const StudyFinalCheck& check = {});

}  // namespace jump::planner
