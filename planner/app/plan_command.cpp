// jump_planner plan: plan one jump, write <out>/<id>.traj, <out>/<id>.yaml (a one-entry library index)
// and <out>/<id>_convergence.csv; --json prints one summary object. Exit 0 feasible, 3 infeasible (the
// violated groups are named), 2 bad usage, 1 a runtime failure (a file that cannot be read or written).
#include <CLI/CLI.hpp>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <sys/stat.h>

#include "commands.h"
#include "jump/json_text.h"
#include "jump_cli/cli.h"
#include "jump_cli/json.h"
#include "jump_cli/task_flags.h"
#include "jump/library_index.h"
#include "jump/robot_model.h"
#include "jump/trajectory.h"
#include "jump_planner/online_plan.h"
#include "jump_planner/plan.h"
#include "jump_planner/planner_config.h"

namespace jump::planner::app {
namespace {

void makeDirs(const std::string& dir) {
  std::string cur;
  std::stringstream ss(dir);
  std::string part;
  if (!dir.empty() && dir[0] == '/') cur = "/";
  while (std::getline(ss, part, '/')) {
    if (part.empty()) continue;
    cur += part + "/";
    ::mkdir(cur.c_str(), 0755);
  }
  struct stat st;
  if (::stat(dir.c_str(), &st) != 0 || !S_ISDIR(st.st_mode))
    throw std::runtime_error("cannot create output directory " + dir);
}

void writeConvergence(const std::string& path, const PlanResult& r, const PlannerConfig& cfg) {
  std::ofstream f(path);
  if (!f) throw std::runtime_error("cannot write " + path);
  f << "evaluations,best_fitness,tier,tier_name,seconds\n";
  for (const auto& p : r.optimizer.history) {
    const std::string name = p.best_tier >= 0 ? constraintGroupName(cfg.tiers[p.best_tier]) : "feasible";
    f << p.evaluations << "," << jsonNumber(p.best_fitness) << "," << p.best_tier << "," << name << ","
      << jsonNumber(p.seconds) << "\n";
  }
}

struct PlanArgs {
  jump::cli::TaskFlags task_flags;
  std::string solver, fitness_mode, out_dir = ".", id, config_path = defaultPlannerConfigPath(),
                                    robot_path = defaultRobotConfigPath();
  long budget = 0;
  uint64_t seed = 1;
  int threads = 0;
  bool json = false, quiet = false, write_infeasible = false;
  std::string warm_start_dir;
  int warm_start_count = 0;  // 0 = the config's warm_start.count
};

void addPlanOptions(CLI::App& app, PlanArgs& a) {
  jump::cli::addTaskFlags(app, &a.task_flags);
  app.add_option("--solver", a.solver, "optimiser: de, sade, lshade, jso, or an NLopt one (default: the config's)");
  app.add_option("--budget", a.budget, "fitness evaluations (default: the config's; warm_start.budget when warm-started)")
      ->check(jump::cli::nonNegative());
  app.add_option("--seed", a.seed, "random seed; a run is reproducible from it whatever the thread count");
  app.add_option("--threads", a.threads, "worker threads (0 = all cores)")->check(jump::cli::nonNegative());
  app.add_option("--fitness-mode", a.fitness_mode, "priority | flat_penalty | feasibility_rules (default: the config's)");
  app.add_option("--out", a.out_dir, "output directory");
  app.add_option("--id", a.id, "file stem of the outputs (default: <family or preset>_s<seed>)");
  app.add_option("--planner-config", a.config_path, "planner config YAML (default: config/planner/default.yaml)");
  app.add_option("--robot-config", a.robot_path, "robot config YAML (default: config/robot/mini_cheetah.yaml)");
  jump::cli::addRenamedOption(app, "--config", "--planner-config");
  jump::cli::addRenamedOption(app, "--robot", "--robot-config");
  app.add_flag("--json", a.json, "print one JSON summary on stdout");
  app.add_flag("--quiet", a.quiet, "no progress on stderr");
  app.add_option("--warm-start", a.warm_start_dir,
                 "library directory: seed the population with the designs of its entries nearest the task");
  app.add_option("--warm-start-count", a.warm_start_count,
                 "how many of the nearest entries seed it (default: the config's warm_start.count)")
      ->check(jump::cli::range(0, 1000));
  app.add_flag("--write-infeasible", a.write_infeasible,
               "also write the best design's trajectory when it is infeasible (its index record says feasible: false)");
}

// The solver, fitness mode and warm-start designs; throws std::invalid_argument for an unknown solver or mode.
void chooseOptimiser(const PlanArgs& a, const RobotModel& robot, const std::shared_ptr<const PlannerConfig>& cfg,
                     const JumpTask& task, PlanOptions* opt) {
  opt->solver = a.solver.empty() ? cfg->default_solver : a.solver;
  (void)makeOptimizer(opt->solver);  // refuses an unknown name with the list
  opt->fitness_mode = a.fitness_mode.empty() ? cfg->mode : fitnessModeFromName(a.fitness_mode);
  if (a.warm_start_dir.empty()) return;
  IndexLoadReport report;
  const LibraryIndex index = readLibraryIndex(a.warm_start_dir + "/index.yaml", &report);
  for (const auto& e : report.errors) std::fprintf(stderr, "jump_planner plan: warm start: %s\n", e.c_str());
  opt->initial_designs = libraryWarmStart(robot, cfg, index, task, opt->fitness_mode, a.warm_start_count);
  if (!a.quiet)
    std::fprintf(stderr, "[plan] warm start: %zu designs from %s\n", opt->initial_designs.size(),
                 a.warm_start_dir.c_str());
}

// Writes <id>.traj (when there is one), <id>_convergence.csv and <id>.yaml; returns the trajectory's path.
std::string writePlanOutputs(const PlanArgs& a, const RobotModel& robot, const PlannerConfig& cfg,
                             const JumpTask& task, const PlanResult& r) {
  makeDirs(a.out_dir);
  const std::string traj_name = a.id + ".traj";
  const std::string traj_path = a.out_dir + "/" + traj_name;
  const std::string csv_name = a.id + "_convergence.csv";
  const bool has_traj = !r.trajectory.frames.empty();
  if (has_traj) writeTrajectory(traj_path, r.trajectory);
  writeConvergence(a.out_dir + "/" + csv_name, r, cfg);
  LibraryIndex index;
  index.robot = robot.name;
  index.entries.push_back(r.toLibraryEntry(task, a.id, has_traj ? traj_name : csv_name));
  writeLibraryIndex(a.out_dir + "/" + a.id + ".yaml", index);
  return traj_path;
}

void printPlanJson(const std::string& id, const JumpTask& task, const PlanResult& r, const std::string& traj_path) {
  using jump::cli::Json;
  Json j;
  j["id"] = id;
  j["task"] = describeTask(task);
  j["feasible"] = r.feasible;
  j["energy_j"] = r.energy_j;
  j["evaluations"] = r.evaluations;
  j["seconds"] = r.seconds;
  j["evaluations_to_first_feasible"] = r.optimizer.evaluations_to_first_feasible;
  j["seconds_to_first_feasible"] =
      r.optimizer.seconds_to_first_feasible < 0 ? Json() : Json(r.optimizer.seconds_to_first_feasible);
  j["violated"] = r.violated;
  j["violation"] = Json::object();
  for (const auto& [name, v] : r.group_violation) j["violation"][name] = v;
  j["landing_position_error_m"] = r.landing_position_error_m;
  j["landing_orientation_error_rad"] = r.landing_orientation_error_rad;
  j["trajectory"] = !r.trajectory.frames.empty() ? Json(traj_path) : Json();
  j["solver"] = r.solver;
  j["seed"] = r.seed;
  j["stop_reason"] = r.optimizer.stop_reason;
  j["final_check_fallbacks"] = r.final_check_fallbacks;
  j["phase_durations"] = jump::cli::jsonVec3(r.phase_durations);
  j["design"] = r.design;
  jump::cli::printJson(j);
}

}  // namespace

int runPlanCommand(int argc, char** argv) {
  CLI::App app{"Plan one energy-optimal jump (paper III) and write its trajectory, index record and convergence."};
  app.name("jump_planner plan");
  PlanArgs a;
  addPlanOptions(app, a);
  if (const int rc = jump::cli::parse(app, argc, argv); rc >= 0) return rc;

  JumpTask task;
  std::shared_ptr<const PlannerConfig> cfg;
  RobotModel robot;
  PlanOptions opt;
  try {
    task = jump::cli::taskFromFlags(a.task_flags);
  } catch (const jump::cli::UsageError& e) {
    std::fprintf(stderr, "jump_planner plan: %s\n", e.what());
    return jump::cli::kExitUsage;
  }
  try {
    cfg = loadPlannerConfig(a.config_path);
    robot = loadRobotModel(a.robot_path);
    chooseOptimiser(a, robot, cfg, task, &opt);
  } catch (const std::invalid_argument& e) {  // an unknown solver or fitness mode
    std::fprintf(stderr, "jump_planner plan: %s\n", e.what());
    return jump::cli::kExitUsage;
  } catch (const std::exception& e) {  // a config, robot or library file
    std::fprintf(stderr, "jump_planner plan: %s\n", e.what());
    return jump::cli::kExitFailure;
  }
  opt.budget = a.budget;
  opt.keep_infeasible_trajectory = a.write_infeasible;
  opt.seed = a.seed;
  opt.threads = a.threads;
  const long total = a.budget > 0 ? a.budget : defaultBudget(*cfg, task, !opt.initial_designs.empty());
  auto last = std::chrono::steady_clock::now();
  if (!a.quiet) {
    opt.progress = [&](const ConvergencePoint& p) {
      const auto now = std::chrono::steady_clock::now();
      if (std::chrono::duration<double>(now - last).count() < 1.0) return;
      last = now;
      const std::string tier = p.best_tier >= 0 ? constraintGroupName(cfg->tiers[p.best_tier]) : "feasible";
      std::fprintf(stderr, "[plan] %ld/%ld evaluations, %.1f s, best %.6g (%s)\n", p.evaluations, total, p.seconds,
                   p.best_fitness, tier.c_str());
    };
  }
  if (a.id.empty())
    a.id = (a.task_flags.preset.empty() ? std::string(familyName(task.family)) : a.task_flags.preset) + "_s" +
           std::to_string(a.seed);

  PlanResult r;
  try {
    r = planJump(robot, cfg, task, opt);
  } catch (const std::invalid_argument& e) {
    std::fprintf(stderr, "jump_planner plan: %s\n", e.what());
    return jump::cli::kExitUsage;
  }
  const std::string traj_path = writePlanOutputs(a, robot, *cfg, task, r);
  if (a.json) {
    printPlanJson(a.id, task, r, traj_path);
  } else if (r.feasible) {
    std::printf("feasible: %s, energy %.2f J, %ld evaluations in %.2f s; landing error %.2e m, %.2e rad -> %s\n",
                describeTask(task).c_str(), r.energy_j, r.evaluations, r.seconds, r.landing_position_error_m,
                r.landing_orientation_error_rad, traj_path.c_str());
  }
  if (!r.feasible) {
    std::string violated;
    for (const auto& v : r.violated) violated += (violated.empty() ? "" : ", ") + v;
    std::fprintf(stderr,
                 "jump_planner plan: no feasible plan for %s after %ld evaluations; still violated: %s\n",
                 describeTask(task).c_str(), r.evaluations, violated.c_str());
    return jump::cli::kExitRefused;
  }
  return jump::cli::kExitOk;
}

}  // namespace jump::planner::app
