// jump_planner compare: the solver study (docs/solver-comparison.md). Runs every arm (solver x fitness
// mode) on every task of a suite over a range of seeds at one evaluation budget, and writes
//   OUT/runs.csv         one line per run
//   OUT/convergence.csv  every improvement of every run (for scripts/plot_convergence.py)
//   OUT/summary.md       the tables per task and solver
//   OUT/study-meta.txt   budget and checksums of the suite, robot and planner files (guards --resume)
// A long study is resumable (--resume skips the runs already in OUT) and splits into shards
// (--shard K/N on a cluster's job array, then --merge).
#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <mutex>
#include <optional>
#include <set>
#include <sstream>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include "commands.h"
#include "jump/progress_bar.h"
#include "jump_cli/cli.h"
#include "jump/atomic_file.h"
#include "jump/crc32.h"
#include "jump/robot_model.h"
#include "jump_planner/optimizer.h"
#include "jump_planner/plan.h"
#include "jump_planner/study_final_check.h"
#include "jump_planner/study_report.h"
#include "jump_planner/study_runner.h"
#include "jump_planner/study_store.h"
#include "jump_planner/study_suite.h"

namespace jump::planner::app {
namespace {

struct CompareOptions {
  std::string suite;
  bool quick = false;
  std::optional<std::vector<std::string>> solvers, modes, arms, tasks;
  std::optional<long> seeds, first_seed, budget;
  int threads = 0;
  std::string out = "study-out";
  std::string robot, planner_config;
  bool resume = false;
  bool progress = false, quiet = false;
  int shard_index = 0, shard_count = 1;  // 0-based index
  bool list_solvers = false;
  std::string summarize;               // --summarize DIR
  std::vector<std::string> merge;      // --merge OUT DIR...
};

// "K/N" with 1 <= K <= N.
void parseShard(const std::string& text, CompareOptions* o) {
  const auto slash = text.find('/');
  const std::string k_text = slash == std::string::npos ? "" : text.substr(0, slash);
  const std::string n_text = slash == std::string::npos ? "" : text.substr(slash + 1);
  if (slash == std::string::npos || !jump::cli::checkUnsigned(k_text).empty() || !jump::cli::checkUnsigned(n_text).empty())
    throw jump::cli::UsageError("--shard: expected K/N, got '" + text + "'");
  const long k = std::stol(k_text), n = std::stol(n_text);
  if (k < 1 || k > n) throw jump::cli::UsageError("--shard: expected 1 <= K <= N, got '" + text + "'");
  o->shard_index = static_cast<int>(k - 1);
  o->shard_count = static_cast<int>(n);
}

// Returns -1 to go on, else the exit code (help, version, bad usage).
int parseOptions(int argc, char** argv, CompareOptions* o) {
  CLI::App app{"The solver study (docs/solver-comparison.md): every arm (solver x fitness mode) on every task of a "
               "suite over a range of seeds at one evaluation budget. Writes OUT/runs.csv, convergence.csv, "
               "summary.md and study-meta.txt. Results do not depend on --threads.",
               "jump_planner compare"};
  std::vector<std::string> solvers, modes, arms, tasks;
  std::string shard;
  app.add_option("--suite", o->suite, "task suite FILE, or NAME for config/study/NAME.yaml");
  app.add_flag("--quick", o->quick, "the CI preset: config/study/quick.yaml and its small defaults");
  auto* solvers_opt = app.add_option("--solvers", solvers, "comma-separated optimizer names, 'all' = every one "
                                                           "(default: the suite's)")->delimiter(',');
  auto* modes_opt = app.add_option("--modes", modes, "fitness modes crossed with the solvers: priority, flat_penalty, "
                                                     "feasibility_rules (default: the suite's)")->delimiter(',');
  auto* arms_opt = app.add_option("--arms", arms, "extra solver:mode arms, e.g. lshade:flat_penalty (default: the "
                                                  "suite's, unless --solvers or --modes is given)")->delimiter(',');
  auto* tasks_opt = app.add_option("--tasks", tasks, "only these tasks of the suite")->delimiter(',');
  app.add_option("--seeds", o->seeds, "seeds per arm (default: the suite's)")->check(jump::cli::range(1, 1000000));
  app.add_option("--first-seed", o->first_seed, "first seed (default: the suite's); seeds S .. S+N-1 for every arm")
      ->check(jump::cli::nonNegative());
  app.add_option("--budget", o->budget, "evaluations per run (default: the suite's)")->check(jump::cli::positive());
  app.add_option("--threads", o->threads, "runs in parallel, each single-threaded (default 0: all hardware threads)")
      ->check(jump::cli::nonNegative());
  app.add_option("--out", o->out, "output directory (default: study-out)");
  app.add_option("--robot-config", o->robot, "robot YAML (default: config/robot/mini_cheetah.yaml)");
  app.add_option("--planner-config", o->planner_config, "planner YAML (default: config/planner/default.yaml)");
  app.add_flag("--list-solvers", o->list_solvers, "print every optimizer name and exit");
  app.add_flag("--resume", o->resume,
               "keep the runs already in OUT (runs.csv or runs.partial.csv of an interrupted study) and run only the "
               "missing ones; refused if budget or input files changed");
  app.add_option("--shard", shard, "run only shard K of N (1-based) of the run matrix, e.g. one job of an array");
  auto* progress = app.add_flag("--progress", o->progress,
                                "progress bar with ETA on stderr even when it is not a terminal (default: on a terminal)");
  app.add_flag("--quiet", o->quiet, "no progress bar")->excludes(progress);
  auto* summarize = app.add_option("--summarize", o->summarize,
                                   "(alone) rewrite DIR/summary.md from DIR/runs.csv or runs.partial.csv");
  auto* merge = app.add_option("--merge", o->merge,
                               "(alone) OUT DIR...: join the runs.csv and convergence.csv of shard directories into OUT")
                    ->expected(2, -1);
  jump::cli::addRenamedOption(app, "--robot", "--robot-config");
  if (const int rc = jump::cli::parse(app, argc, argv); rc >= 0) return rc;
  try {
    size_t given = 0;
    for (const CLI::Option* opt : app.get_options()) given += opt->count() > 0 ? 1 : 0;
    if ((summarize->count() || merge->count()) && given > 1)
      throw jump::cli::UsageError("--summarize and --merge take no other option");
    if (o->list_solvers || !o->summarize.empty() || !o->merge.empty()) return -1;
    if (solvers_opt->count()) o->solvers = solvers;
    if (modes_opt->count()) o->modes = modes;
    if (arms_opt->count()) o->arms = arms;
    if (tasks_opt->count()) o->tasks = tasks;
    if (!shard.empty()) parseShard(shard, o);
    if (o->quick && o->suite.empty()) o->suite = studySuitePath("quick");
    if (o->suite.empty()) throw jump::cli::UsageError("--suite FILE (or --quick) is required");
    if (!std::filesystem::exists(o->suite) && o->suite.find('/') == std::string::npos) o->suite = studySuitePath(o->suite);
  } catch (const jump::cli::UsageError& e) {
    std::fprintf(stderr, "jump_planner compare: %s\n", e.what());
    return jump::cli::kExitUsage;
  }
  return -1;
}

// "all" -> every optimizer name; duplicates dropped, order kept.
std::vector<std::string> expandSolvers(const std::vector<std::string>& names) {
  std::vector<std::string> out;
  for (const auto& n : names) {
    if (n == "all") {
      for (const auto& k : optimizerNames()) out.push_back(k);
    } else {
      out.push_back(n);
    }
  }
  std::vector<std::string> unique;
  for (const auto& n : out)
    if (std::find(unique.begin(), unique.end(), n) == unique.end()) unique.push_back(n);
  return unique;
}

StudyPlan buildPlan(const StudySuite& suite, const CompareOptions& o) {
  StudyPlan plan;
  if (o.tasks) {
    for (const auto& name : *o.tasks) {
      const auto it = std::find_if(suite.tasks.begin(), suite.tasks.end(), [&](const StudyTask& t) { return t.name == name; });
      if (it == suite.tasks.end()) throw std::invalid_argument("--tasks: no task '" + name + "' in " + o.suite);
      plan.tasks.push_back(*it);
    }
  } else {
    plan.tasks = suite.tasks;
  }
  const auto solvers = expandSolvers(o.solvers ? *o.solvers : suite.defaults.solvers);
  const auto modes = o.modes ? *o.modes : suite.defaults.modes;
  // Throw with the known names / variants.
  auto checkMode = [&](const std::string& m) {
    fitnessModeFromName(splitModeVariant(m).first);
    configForMode(PlannerConfig{}, suite, m);
  };
  for (const auto& m : modes) checkMode(m);
  plan.arms = crossArms(solvers, modes);
  std::vector<std::string> extra;
  if (o.arms)
    extra = *o.arms;
  else if (!o.solvers && !o.modes)
    extra = suite.defaults.arms;
  for (const auto& text : extra) {
    const StudyArm a = parseArm(text, modes.empty() ? "priority" : modes.front());
    checkMode(a.mode);
    const bool dup = std::any_of(plan.arms.begin(), plan.arms.end(),
                                 [&](const StudyArm& b) { return b.solver == a.solver && b.mode == a.mode; });
    if (!dup) plan.arms.push_back(a);
  }
  if (plan.arms.empty()) throw std::invalid_argument("no solver to run (--solvers)");
  plan.seeds = static_cast<int>(o.seeds.value_or(suite.defaults.seeds));
  plan.first_seed = static_cast<uint64_t>(o.first_seed.value_or(static_cast<long>(suite.defaults.first_seed)));
  plan.budget = o.budget.value_or(suite.defaults.budget);
  plan.workers = o.threads > 0 ? o.threads : std::max(1u, std::thread::hardware_concurrency());
  plan.shard_index = o.shard_index;
  plan.shard_count = o.shard_count;
  return plan;
}

std::string commandLine(int argc, char** argv) {
  std::string s = "jump_planner";
  for (int i = 0; i < argc; ++i) s += std::string(" ") + argv[i];
  return s;
}

void writeText(const std::string& path, const std::string& text) { writeFileAtomically(path, text.data(), text.size()); }

// --summarize DIR: summary.md again from DIR/runs.csv, or from DIR/runs.partial.csv of an interrupted study.
int summarizeOnly(const std::string& dir) {
  std::string path = dir + "/runs.csv";
  bool partial = false;
  if (!std::filesystem::exists(path)) {
    path = dir + "/runs.partial.csv";
    partial = true;
  }
  std::ifstream in(path);
  if (!in) {
    std::fprintf(stderr, "jump_planner compare --summarize: no %s/runs.csv or runs.partial.csv\n", dir.c_str());
    return jump::cli::kExitFailure;
  }
  std::stringstream text;
  text << in.rdbuf();
  const std::vector<StudyRun> runs = readRunsCsv(text.str());
  std::set<uint64_t> seeds;
  for (const auto& r : runs) seeds.insert(r.seed);
  StudyReportHeader header;
  header.title = std::string("Solver study") + (partial ? " (interrupted: the runs finished so far)" : "");
  header.command = "jump_planner compare --summarize " + dir + " (from " + path + ")";
  header.machine = describeMachine();
  for (const auto& r : runs) header.budget = std::max(header.budget, r.result.evaluations);
  header.seeds = static_cast<int>(seeds.size());
  writeText(dir + "/summary.md", studyMarkdown(summarizeStudy(runs), header));
  std::fprintf(stderr, "compare: %zu runs from %s -> %s/summary.md\n", runs.size(), path.c_str(), dir.c_str());
  return 0;
}

// --merge OUT DIR...: the shards of one study joined into OUT.
int mergeOnly(const std::string& out, const std::vector<std::string>& dirs) {
  StoredStudy all;
  std::string meta;
  try {
    all = mergeStoredStudies(dirs, &meta);
  } catch (const std::invalid_argument& e) {
    std::fprintf(stderr, "jump_planner compare --merge: %s\n", e.what());
    return 2;
  }
  std::filesystem::create_directories(out);
  writeText(out + "/study-meta.txt", meta);
  writeText(out + "/runs.csv", all.runs_csv);
  writeText(out + "/convergence.csv", all.convergence_csv);
  std::fprintf(stderr, "compare: merged %zu runs from %zu shards into %s\n", all.runs.size(), dirs.size(), out.c_str());
  return summarizeOnly(out);
}

// A resumed study must have been run with the same budget and input files (`meta`); then the runs it holds
// are skipped. Returns an exit code on refusal, -1 to go on.
int resumeStudy(const CompareOptions& options, const std::string& meta, StoredStudy* previous, StudyPlan* plan) {
  if (!options.resume || !(std::filesystem::exists(options.out + "/runs.partial.csv") ||
                           std::filesystem::exists(options.out + "/runs.csv")))
    return -1;
  const std::string meta_path = options.out + "/study-meta.txt";
  std::ifstream meta_in(meta_path);
  std::stringstream old_meta;
  old_meta << meta_in.rdbuf();
  if (!meta_in || old_meta.str() != meta) {
    std::fprintf(stderr,
                 "jump_planner compare --resume: %s was run with another budget or other suite, robot or planner "
                 "files (%s differs or is missing); use a new --out\n",
                 options.out.c_str(), meta_path.c_str());
    return 2;
  }
  try {
    *previous = loadStoredStudy(options.out);
  } catch (const std::invalid_argument& e) {
    std::fprintf(stderr, "jump_planner compare --resume: %s\n", e.what());
    return 2;
  }
  plan->skip = [previous](const std::string& task, const StudyArm& arm, uint64_t seed) {
    return previous->keys.count(studyRunKey(task, arm.solver, arm.mode, seed)) > 0;
  };
  return -1;
}

// One line per finished run: "[done/all] task solver:mode seed S: outcome, evaluations, times (stop reason)".
std::string runLine(const StudyRun& r, size_t done, size_t all) {
  const auto& res = r.result;
  char best[64];
  if (res.best.feasible && !res.best_x.empty())
    std::snprintf(best, sizeof best, "feasible E=%.2f J", res.best.energy);
  else
    std::snprintf(best, sizeof best, "infeasible (worst tier %d)", res.best.worst_tier);
  char final_check[64] = "";
  if (r.final_feasible == 1)
    std::snprintf(final_check, sizeof final_check, ", 1 ms check feasible E=%.2f J", r.final_energy_j);
  else if (r.final_feasible == 0)
    std::snprintf(final_check, sizeof final_check, ", 1 ms check infeasible");
  char line[512];
  std::snprintf(line, sizeof line, "[%zu/%zu] %s %s:%s seed %llu: %s%s, %ld evals, first feasible %ld, %.2f s wall %.2f s CPU (%s)",
                done, all, r.task.c_str(), r.solver.c_str(), r.mode.c_str(), static_cast<unsigned long long>(r.seed), best, final_check,
                res.evaluations, res.evaluations_to_first_feasible, res.seconds, r.cpu_seconds, res.stop_reason.c_str());
  return line;
}

// Finished runs are appended as they come (in completion order) so an interrupted study loses nothing:
// a run's convergence rows first, then its run line (a run without its line is redone on resume). Each run's
// line goes above the progress bar (jump/progress_bar.h) on a terminal or with --progress, else to stderr.
class RunJournal {
 public:
  RunJournal(const CompareOptions& options, const StoredStudy& previous)
      : partial_path_(options.out + "/runs.partial.csv"),
        convergence_path_(options.out + "/convergence.partial.csv"),
        bar_wanted_(!options.quiet && (options.progress || ProgressBar::isTerminal(stderr))) {
    writeText(partial_path_, previous.runs.empty() ? runsCsvHeader() : previous.runs_csv);
    writeText(convergence_path_, previous.runs.empty()
                                     ? std::string("task,solver,mode,seed,evaluations,best_fitness,best_tier,seconds\n")
                                     : previous.convergence_csv);
    partial_.open(partial_path_, std::ios::app);
    partial_convergence_.open(convergence_path_, std::ios::app);
  }

  void runDone(const StudyRun& r, size_t done, size_t all) {
    std::string rows = convergenceCsv({r});
    rows.erase(0, rows.find('\n') + 1);
    partial_convergence_ << rows << std::flush;
    partial_ << runCsvLine(r) << std::flush;
    const bool feasible = r.result.best.feasible && !r.result.best_x.empty();
    const std::string line = runLine(r, done, all);
    (feasible ? feasible_runs_ : infeasible_runs_)++;
    if (!bar_wanted_) {
      std::fprintf(stderr, "%s\n", line.c_str());
      return;
    }
    if (!bar_) {
      ProgressStyle style;
      style.title = "compare";
      style.items = "run(s) to do";
      style.scroll = true;
      bar_ = std::make_unique<ProgressBar>(stderr, static_cast<long>(all), -1, style);
      ticker_ = std::make_unique<ProgressTicker>(bar_.get());
    }
    bar_->taskDone(static_cast<long>(done), feasible_runs_, infeasible_runs_, line);
  }

  // Ends the bar and closes the partial files.
  void finish() {
    ticker_.reset();
    if (bar_) bar_->finish();
    partial_.close();
    partial_convergence_.close();
  }
  // Every run's rows, previous ones included (the partial file holds them all, in completion order).
  void publishConvergence(const std::string& out) { std::filesystem::rename(convergence_path_, out + "/convergence.csv"); }
  // Once runs.csv and the summary are written the partial run lines are redundant.
  void removePartial() { std::filesystem::remove(partial_path_); }

 private:
  std::string partial_path_, convergence_path_;
  bool bar_wanted_;
  std::ofstream partial_, partial_convergence_;
  std::unique_ptr<ProgressBar> bar_;
  std::unique_ptr<ProgressTicker> ticker_;
  long feasible_runs_ = 0, infeasible_runs_ = 0;
};

void printStudyStart(const StudyPlan& plan, const CompareOptions& options, const StoredStudy& previous) {
  const size_t total = plan.tasks.size() * plan.arms.size() * static_cast<size_t>(plan.seeds);
  std::fprintf(stderr, "compare: %zu tasks x %zu arms x %d seeds = %zu runs of %ld evaluations, %d in parallel -> %s\n",
               plan.tasks.size(), plan.arms.size(), plan.seeds, total, plan.budget, plan.workers, options.out.c_str());
  if (plan.shard_count > 1)
    std::fprintf(stderr, "compare: shard %d of %d (every %d-th run)\n", plan.shard_index + 1, plan.shard_count,
                 plan.shard_count);
  if (!previous.runs.empty()) std::fprintf(stderr, "compare: resuming, %zu runs already done\n", previous.runs.size());
}

// OUT/summary.md over every run, previous ones included.
void writeSummary(const std::string& out, const StudySuite& suite, const StudyPlan& plan,
                  const std::vector<StudyRun>& all_runs, const StoredStudy& previous, const std::string& command,
                  double wall) {
  StudyReportHeader header;
  header.title = "Solver study: " + suite.name;
  header.command = command;
  header.machine = describeMachine();
  header.budget = plan.budget;
  header.seeds = plan.seeds;
  header.workers = plan.workers;
  header.wall_seconds = wall;
  if (!previous.runs.empty())
    header.command += " (resumed: " + std::to_string(previous.runs.size()) + " runs from earlier invocations)";
  writeText(out + "/summary.md", studyMarkdown(summarizeStudy(all_runs), header));
}

}  // namespace

int runCompareCommand(int argc, char** argv) {
  CompareOptions options;
  if (const int rc = parseOptions(argc, argv, &options); rc >= 0) return rc;
  if (!options.summarize.empty()) return summarizeOnly(options.summarize);
  if (!options.merge.empty())
    return mergeOnly(options.merge.front(), std::vector<std::string>(options.merge.begin() + 1, options.merge.end()));
  if (options.list_solvers) {
    for (const auto& n : optimizerNames()) std::printf("%s\n", n.c_str());
    return jump::cli::kExitOk;
  }
  StudySuite suite;
  StudyPlan plan;
  try {
    suite = loadStudySuite(options.suite);
    plan = buildPlan(suite, options);
  } catch (const std::invalid_argument& e) {  // an unknown task, solver or mode
    std::fprintf(stderr, "jump_planner compare: %s (jump_planner compare --help)\n", e.what());
    return jump::cli::kExitUsage;
  }
  const std::string robot_path = options.robot.empty() ? defaultRobotConfigPath() : options.robot;
  const std::string planner_path = options.planner_config.empty() ? defaultPlannerConfigPath() : options.planner_config;
  const RobotModel robot = loadRobotModel(robot_path);
  const auto config = loadPlannerConfig(planner_path);
  std::filesystem::create_directories(options.out);

  // What the runs depend on; a resumed study must not mix runs of another budget or other input files.
  const std::string meta = studyMeta(plan.budget, options.suite, robot_path, planner_path);
  StoredStudy previous;
  if (const int rc = resumeStudy(options, meta, &previous, &plan); rc >= 0) return rc;
  writeText(options.out + "/study-meta.txt", meta);
  printStudyStart(plan, options, previous);

  RunJournal journal(options, previous);
  const auto start = std::chrono::steady_clock::now();
  auto makeProblem = [&](const StudyTask& t, const std::string& mode) {
    const auto variant = std::make_shared<const PlannerConfig>(configForMode(*config, suite, mode));
    return makeJumpProblem(robot, variant, t.task, fitnessModeFromName(splitModeVariant(mode).first));
  };
  auto makeSolver = [](const std::string& name) -> std::unique_ptr<Optimizer> {
    try {
      return makeOptimizer(name);
    } catch (const std::invalid_argument&) {
      return nullptr;
    }
  };
  std::vector<StudyRun> runs;
  try {
    StudyFinalCheck finalCheck = [](const Problem& problem, const double* x, double* energy) -> std::optional<bool> {
      const auto c = finalCheckOfDesign(problem, std::vector<double>(x, x + problem.dimension()));
      if (!c) return std::nullopt;
      *energy = c->energy_j;
      return c->feasible;
    };
    runs = runStudy(
        plan, makeProblem, makeSolver,
        [&journal](const StudyRun& r, size_t done, size_t all) { journal.runDone(r, done, all); }, finalCheck);
  } catch (const std::invalid_argument& e) {
    std::fprintf(stderr, "jump_planner compare: %s (known: ", e.what());
    for (const auto& n : optimizerNames()) std::fprintf(stderr, "%s ", n.c_str());
    std::fprintf(stderr, ")\n");
    return 2;
  }
  journal.finish();
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::vector<StudyRun> all_runs = previous.runs;
  all_runs.insert(all_runs.end(), runs.begin(), runs.end());
  sortRunsInPlanOrder(plan, &all_runs);
  writeText(options.out + "/runs.csv", runsCsv(all_runs));
  journal.publishConvergence(options.out);
  writeSummary(options.out, suite, plan, all_runs, previous, commandLine(argc, argv), wall);
  journal.removePartial();
  std::fprintf(stderr, "compare: %zu runs in %.1f s (%zu in all); wrote %s/{runs.csv,convergence.csv,summary.md}\n",
               runs.size(), wall, all_runs.size(),
               options.out.c_str());
  return 0;
}

}  // namespace jump::planner::app
