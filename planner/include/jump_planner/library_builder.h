#pragma once
// Building a pre-motion library from a spec (paper III-E, docs/library.md): plan every task (optionally one
// shard of them), one per-task record and trajectory file each, written atomically; resumable; the index
// sorted by energy. Planning itself is injected (planJump in production, a fake in tests).
#include <cstdio>
#include <functional>
#include <string>
#include <vector>

#include "jump/library_index.h"
#include "jump/trajectory.h"
#include "jump_planner/library_spec.h"

namespace jump::planner {

// What planning one task produced. entry.id/file/task are filled by the builder; the planner fills the rest
// (feasible, violated, energy, design, phase times, solver, seed, evaluations, seconds).
struct TaskPlanOutcome {
  LibraryEntry entry;
  Trajectory trajectory;  // frames when feasible; ignored otherwise
};
// Plans one task with the given evaluation budget on `threads` threads. Must be deterministic in
// (task, budget, seed) whatever `threads`. May throw: the task is then reported and left unfinished.
using TaskPlanner = std::function<TaskPlanOutcome(const LibraryTaskSpec& task, long budget, int threads)>;

// The production planner: planJump with the spec's robot and planner config.
TaskPlanner makeJumpTaskPlanner(const LibrarySpec& spec);
// Tasks the planner would refuse (its own geometric checks, e.g. a desk landing too close to the edge), one
// "id: reason" line each; empty when every task can be planned.
std::vector<std::string> tasksThePlannerRefuses(const LibrarySpec& spec);

struct BuildOptions {
  std::string out_dir;
  int threads = 1;            // total threads: tasks run in parallel, the rest go to each task's population
  int shard_index = 0;        // 0-based shard of this run ...
  int shard_count = 1;        // ... of this many (task i belongs to shard i % shard_count)
  double budget_scale = 1.0;  // multiplies every task's budget
  long stop_after = -1;       // test hook: stop (as if killed) after this many newly planned tasks; -1 = off
  bool retry_infeasible = false;  // replan tasks recorded infeasible (e.g. after a planner improvement)
  std::FILE* progress = stderr;  // progress bar and ETA; nullptr = silent
};

struct BuildReport {
  long shard_tasks = 0;  // tasks of this shard
  long resumed = 0;      // already finished on disk (record present, trajectory verified)
  long planned = 0;      // planned in this run
  long feasible = 0;     // feasible entries in the index (resumed + planned)
  long infeasible = 0;   // recorded as infeasible
  std::vector<std::string> errors;  // tasks that failed with an exception (not recorded; rerun retries them)
  bool stopped_early = false;       // stop_after reached: only index.partial.yaml was written
  double seconds = 0;               // wall time of this run
  double cpu_seconds = 0;           // CPU time of the process during this run (all threads)
};

// Every build run appends one line to <out_dir>/build-log.csv (started UTC, shard, tasks planned, feasible,
// wall and CPU seconds, threads), so the cost of a library built over several resumed runs is summed from
// measurements, not guessed.
constexpr const char* kBuildLogName = "build-log.csv";

// File layout in the library directory: <id>.traj per feasible task; tasks/<id>.yaml per task (the record,
// written after the trajectory; infeasible entries name their record as `file`); index.partial.yaml during
// the build, replaced by index.yaml once every task of the shard is finished.
constexpr const char* kPartialIndexName = "index.partial.yaml";
std::string taskRecordPath(const std::string& dir, const std::string& id);
std::string trajectoryFileName(const std::string& id);
std::string recordFileName(const std::string& id);  // relative to the library dir: "tasks/<id>.yaml"

// Reads a task record; returns false (with the reason) when it is missing, unreadable, or does not match the
// task/budget (a spec change), or its trajectory does not verify. On success fills `entry`.
bool readFinishedTask(const std::string& dir, const LibraryTaskSpec& task, long budget, LibraryEntry* entry,
                      std::string* why);
// Writes the record of a finished task (after its trajectory file), atomically.
void writeTaskRecord(const std::string& dir, const LibraryEntry& entry, const LibraryTaskSpec& task, long budget,
                     const std::string& spec_name);

BuildReport buildLibrary(const LibrarySpec& spec, const BuildOptions& options, const TaskPlanner& planner);

// Merges shard directories into `out_dir`: copies every shard's verified records and trajectories, refuses
// conflicting duplicates, writes the merged index. Problems are listed in `errors` (entries that could not
// be merged); returns the merged index.
LibraryIndex mergeLibraries(const std::vector<std::string>& shard_dirs, const std::string& out_dir,
                            std::vector<std::string>* errors);

// Parses "K/N" (1-based K) into 0-based index and count; throws std::invalid_argument.
void parseShard(const std::string& text, int* index, int* count);

}  // namespace jump::planner
