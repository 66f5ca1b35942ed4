#pragma once
// Tabulating a solver study: per-run CSV, convergence samples, and markdown tables per task and solver.
#include <string>
#include <vector>

#include "jump_planner/study_runner.h"

namespace jump::planner {

// One arm (task, solver, fitness mode) over its seeds.
struct ArmSummary {
  std::string task, family, solver, mode;
  int dimension = 0;
  int runs = 0;
  // "Feasible" is the planner's final 1 ms check of the best design where the run has one (the jump
  // problem: what `jump_planner plan` reports), else the Problem's own verdict (analytic problems).
  int feasible_runs = 0;
  int final_checked_runs = 0;     // runs judged by the final check
  int grid_feasible_runs = 0;     // best design feasible by the optimised Problem itself (optimisation grid)
  bool not_applicable = false;   // every run refused by the solver
  std::string note;              // the solver's reason when not applicable, or error messages
  // Energies (J) over the feasible runs; NaN when none was feasible.
  double best_energy = 0, median_energy = 0;
  // Medians over ALL runs, a never-feasible run counting as infinitely slow: +inf when fewer than half
  // the runs got feasible.
  double median_evals_to_first_feasible = 0;
  double median_seconds_to_first_feasible = 0;
  double median_evals_to_first_grid_feasible = 0;  // the optimiser's own first-feasible figure
  double median_best_fitness = 0;  // over all runs (mode-dependent scale)
  double median_seconds = 0;       // wall time of a whole run
  double median_evaluations = 0;   // evaluations used (< budget when a solver stopped early)
  double median_cpu_us_per_evaluation = 0;  // CPU time of a run / its evaluations (rollout + solver)
  double feasibilityRate() const { return runs ? static_cast<double>(feasible_runs) / runs : 0; }
};

std::vector<ArmSummary> summarizeStudy(const std::vector<StudyRun>& runs);

// runs.csv: one line per run (task, family, solver, mode, seed, feasible, best fitness, best energy, best
// tier, evaluations, seconds, evaluations and seconds to first feasible, stop reason).
std::string runsCsv(const std::vector<StudyRun>& runs);
std::string runsCsvHeader();
std::string runCsvLine(const StudyRun& run);
// convergence.csv: every improvement of every run (task, solver, mode, seed, evaluations, best fitness,
// best tier, seconds); the plot script turns them into median curves.
std::string convergenceCsv(const std::vector<StudyRun>& runs);
// Reads runs.csv (or runs.partial.csv) back: every column of runsCsv, no history. Throws
// std::invalid_argument naming the line of a malformed row.
std::vector<StudyRun> readRunsCsv(const std::string& text);

struct StudyReportHeader {
  std::string title;
  std::string command;  // the command line that produced it
  std::string machine;  // nproc, CPU model
  long budget = 0;
  int seeds = 0;
  int workers = 0;
  double wall_seconds = 0;
};
// Markdown: an overall table per solver and mode, then one table per task with a row per solver and mode.
std::string studyMarkdown(const std::vector<ArmSummary>& arms, const StudyReportHeader& header);

// "2 x AMD EPYC ..." from std::thread::hardware_concurrency and /proc/cpuinfo.
std::string describeMachine();

}  // namespace jump::planner
