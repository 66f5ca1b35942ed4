// jump_planner library | select | merge: build a pre-motion library from a spec (resumable, shardable),
// choose a library trajectory for a task, merge shard directories (docs/library.md).
#include <CLI/CLI.hpp>

#include <cmath>
#include <cstdio>
#include <thread>

#include "commands.h"
#include "jump/trajectory_library.h"
#include "jump_cli/cli.h"
#include "jump_cli/json.h"
#include "jump_cli/task_flags.h"
#include "jump_planner/library_builder.h"
#include "jump_planner/library_progress.h"

namespace jump::planner::app {
namespace {

int parseOrExit(CLI::App& app, int argc, char** argv) { return jump::cli::parse(app, argc, argv); }

}  // namespace

// Exit codes: 0 every task of the shard finished (feasible or recorded infeasible); 1 some task failed with an
// error (rerun retries it) or the spec cannot be read; 2 bad arguments, or a spec the planner refuses;
// 5 stopped by --stop-after (testing).
int runLibraryCommand(int argc, char** argv) {
  CLI::App app{"Build a pre-motion library from a spec (paper III-E). Resumable: a rerun skips finished tasks.",
               "jump_planner library"};
  std::string spec_path, shard = "1/1";
  BuildOptions opt;
  opt.threads = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  bool quiet = false, list = false;
  app.add_option("--spec", spec_path, "library spec YAML (config/library/small.yaml, full.yaml)")->required();
  app.add_option("--out", opt.out_dir, "library directory (created; reused to resume)");
  app.add_flag("--list", list, "print the spec's tasks of this shard (id, seed, budget, task) and exit");
  app.add_option("--threads", opt.threads, "threads (default: all cores); results do not depend on it")
      ->check(jump::cli::positive());
  app.add_option("--shard", shard, "plan only shard K of N (1-based, task i belongs to shard i % N + 1)");
  app.add_option("--budget-scale", opt.budget_scale, "multiply every task's evaluation budget")->check(jump::cli::positive());
  app.add_option("--stop-after", opt.stop_after, "testing: stop after planning this many tasks, as if killed");
  app.add_flag("--retry-infeasible", opt.retry_infeasible, "replan tasks recorded infeasible (after a planner change)");
  app.add_flag("--quiet", quiet, "no progress bar");
  if (const int rc = parseOrExit(app, argc, argv); rc >= 0) return rc;
  LibrarySpec spec;
  try {
    parseShard(shard, &opt.shard_index, &opt.shard_count);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "jump_planner library: %s\n", e.what());
    return jump::cli::kExitUsage;
  }
  try {
    spec = loadLibrarySpec(spec_path);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "jump_planner library: %s\n", e.what());
    return jump::cli::kExitFailure;
  }
  // Refuse the spec up front if the planner would refuse some of its tasks (not hours into the build).
  if (const auto refused = tasksThePlannerRefuses(spec); !refused.empty()) {
    std::fprintf(stderr, "jump_planner library: %s: the planner refuses %zu task(s):\n", spec_path.c_str(), refused.size());
    for (const auto& r : refused) std::fprintf(stderr, "  %s\n", r.c_str());
    return jump::cli::kExitUsage;
  }
  if (list) {
    long budget_total = 0, n = 0;
    for (size_t i = 0; i < spec.tasks.size(); ++i) {
      if (static_cast<int>(i % static_cast<size_t>(opt.shard_count)) != opt.shard_index) continue;
      const LibraryTaskSpec& t = spec.tasks[i];
      const long budget = std::max(1L, std::lround(static_cast<double>(t.budget) * opt.budget_scale));
      std::printf("%s\tseed %llu\tbudget %ld\t%s\n", t.id.c_str(), static_cast<unsigned long long>(t.seed), budget,
                  describeTask(t.task).c_str());
      budget_total += budget;
      ++n;
    }
    std::printf("# %ld task(s), %ld evaluations in total\n", n, budget_total);
    return 0;
  }
  if (opt.out_dir.empty()) {
    std::fprintf(stderr, "jump_planner library: --out DIR is required\n");
    return jump::cli::kExitUsage;
  }
  opt.progress = quiet ? nullptr : stderr;
  const TaskPlanner planner = makeJumpTaskPlanner(spec);
  const BuildReport r = buildLibrary(spec, opt, planner);
  std::fprintf(stderr,
               "library %s shard %d/%d: %ld task(s), %ld resumed, %ld planned, %ld feasible, %ld infeasible, "
               "%zu failed, %s wall, %s CPU -> %s/index.yaml\n",
               spec.name.c_str(), opt.shard_index + 1, opt.shard_count, r.shard_tasks, r.resumed, r.planned,
               r.feasible, r.infeasible, r.errors.size(), ProgressBar::formatDuration(r.seconds).c_str(),
               ProgressBar::formatDuration(r.cpu_seconds).c_str(), opt.out_dir.c_str());
  for (const auto& e : r.errors) std::fprintf(stderr, "  failed: %s\n", e.c_str());
  if (r.stopped_early) return 5;
  return r.errors.empty() ? 0 : 1;
}

// Exit codes: 0 chosen; 3 refused (reason and distance printed); 1 the library could not be loaded; 2 bad
// arguments.
int runSelectCommand(int argc, char** argv) {
  CLI::App app{"Choose the library trajectory for a task within its family and obstacle layout, certified "
               "first: an exact match, else the least energy within the accuracy band, else the nearest within "
               "tolerance.",
               "jump_planner select"};
  std::string dir;
  jump::cli::TaskFlags flags;
  SelectorOptions opt;
  bool json = false, permissive = false;
  app.add_option("--library", dir, "library directory (holds index.yaml)")->required();
  jump::cli::addTaskFlags(app, &flags);
  app.add_option("--tolerance", opt.tolerance, "largest normalised feature distance accepted (default 1)");
  app.add_option("--accuracy-distance", opt.accuracy_distance_m, "accuracy band: landing distance, m (default 0.02)");
  app.add_option("--accuracy-rotation", opt.accuracy_rotation_rad, "accuracy band: rotation, rad (default 2 deg)");
  app.add_option("--accuracy-height", opt.accuracy_height_m,
                 "accuracy band: landing and obstacle heights, m (default 0.01)");
  app.add_option("--accuracy-position", opt.accuracy_position_m,
                 "accuracy band: obstacle extents and desk edge, m (default 0.02)");
  app.add_flag("--require-certified", opt.require_certified, "only entries the simulator certified");
  app.add_flag("--allow-lower-obstacles", permissive,
               "also accept entries planned for a lower ground obstacle / higher aerial edge than the task's");
  app.add_flag("--json", json, "print one JSON object on stdout");
  if (const int rc = parseOrExit(app, argc, argv); rc >= 0) return rc;
  opt.conservative_obstacles = !permissive;
  JumpTask task;
  try {
    task = jump::cli::taskFromFlags(flags);
  } catch (const jump::cli::UsageError& e) {
    std::fprintf(stderr, "jump_planner select: %s\n", e.what());
    return jump::cli::kExitUsage;
  }
  IndexLoadReport report;
  TrajectoryLibrary lib;
  try {
    lib = TrajectoryLibrary::load(dir, &report);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "jump_planner select: %s\n", e.what());
    return 1;
  }
  for (const auto& e : report.errors) std::fprintf(stderr, "library: refused %s\n", e.c_str());
  const Selection s = lib.select(task, opt);
  if (json) {
    using jump::cli::Json;
    Json j;
    j["ok"] = s.ok;
    j["task"] = describeTask(task);
    j["distance"] = s.distance;
    j["rule"] = selectionRuleName(s.rule);
    if (s.ok) {
      j["id"] = s.entry->id;
      j["file"] = dir + "/" + s.entry->file;
      j["energy_j"] = s.entry->optimal_energy_cost;
      j["certified"] = s.entry->has_certification && s.entry->certification.certified;
      j["entry_task"] = describeTask(s.entry->task);
      j["duration_s"] = s.trajectory->duration();
    } else {
      j["reason"] = s.reason;
    }
    j["library_entries"] = lib.size();
    j["load_errors"] = report.errors.size();
    jump::cli::printJson(j);
  } else if (s.ok) {
    std::printf("chose %s (%s/%s) by rule %s\n  planned for: %s\n  distance %.4g (tolerance %.4g), energy %.4g J, "
                "%s, %.3f s\n",
                s.entry->id.c_str(), dir.c_str(), s.entry->file.c_str(), selectionRuleName(s.rule),
                describeTask(s.entry->task).c_str(), s.distance, opt.tolerance, s.entry->optimal_energy_cost,
                s.entry->has_certification && s.entry->certification.certified ? "certified" : "not certified",
                s.trajectory->duration());
  } else {
    if (s.distance > 0)
      std::printf("refused: %s (nearest distance %.4g, tolerance %.4g) for %s\n", s.reason, s.distance,
                  opt.tolerance, describeTask(task).c_str());
    else
      std::printf("refused: %s for %s\n", s.reason, describeTask(task).c_str());
  }
  return s.ok ? jump::cli::kExitOk : jump::cli::kExitRefused;
}

// Exit codes: 0 merged cleanly; 1 some entries could not be merged (listed; the rest are in the index);
// 2 bad arguments.
int runMergeCommand(int argc, char** argv) {
  CLI::App app{"Merge library shard directories (e.g. a Slurm job array's --shard K/N outputs) into one library.",
               "jump_planner merge"};
  std::string out;
  std::vector<std::string> shards;
  app.add_option("--out", out, "merged library directory")->required();
  app.add_option("shards", shards, "shard directories")->required();
  if (const int rc = parseOrExit(app, argc, argv); rc >= 0) return rc;
  std::vector<std::string> errors;
  const LibraryIndex idx = mergeLibraries(shards, out, &errors);
  long feasible = 0;
  for (const auto& e : idx.entries) feasible += e.feasible;
  std::fprintf(stderr, "merged %zu shard(s): %zu entries (%ld feasible) -> %s/index.yaml\n", shards.size(),
               idx.entries.size(), feasible, out.c_str());
  for (const auto& e : errors) std::fprintf(stderr, "  not merged: %s\n", e.c_str());
  return errors.empty() ? 0 : 1;
}

}  // namespace jump::planner::app
