#pragma once
// A pre-motion library spec (config/library/*.yaml, docs/library.md): the sampled task space, per family,
// and the solver/budget/seed policy. Expanding a spec gives the same task list, ids and seeds every time.
#include <cstdint>
#include <string>
#include <vector>

#include "jump/jump_task.h"

namespace jump::planner {

// One task of the library, fully determined by the spec.
struct LibraryTaskSpec {
  std::string id;     // unique, "<group>_<NNN>" for sampled tasks or the spec's own id for listed tasks
  std::string group;  // the group (or "tasks") it came from
  JumpTask task;
  std::string solver;
  long budget = 0;    // evaluations, before --budget-scale
  uint64_t seed = 0;  // taskSeed(spec seed, id)
};

struct LibrarySpec {
  std::string name;
  std::string robot_path;           // absolute after loading
  std::string planner_config_path;  // absolute after loading
  std::string solver;
  long budget = 0;
  uint64_t seed = 0;
  // A task whose search ends infeasible is planned again from up to this many further seeds (restartSeed), as
  // a user would rerun it; the first feasible plan is kept. Feasible tasks are never replanned.
  int restarts = 0;
  std::vector<LibraryTaskSpec> tasks;  // groups in spec order, then the listed tasks
};

// Reads and expands a spec. Relative robot/planner paths are resolved against JUMP_CONFIG_DIR. Every
// problem (unknown key, bad range, invalid task, duplicate id...) is collected; throws ConfigError with the
// whole list.
LibrarySpec loadLibrarySpec(const std::string& path);
// `what` names the text in messages (its file for loadLibrarySpec).
LibrarySpec parseLibrarySpec(const std::string& yaml_text, const std::string& what = "(text)");

// Deterministic per-task seed: splitmix64 of the spec seed mixed with FNV-1a of the id.
uint64_t taskSeed(uint64_t spec_seed, const std::string& id);
// The seed of restart k >= 1 of a task whose own seed is task_seed (restart 0 is task_seed itself).
uint64_t restartSeed(uint64_t task_seed, int k);

// Low-discrepancy point i (0-based) of the Halton sequence in `dims` dimensions (bases 2, 3, 5, ...), in
// [0, 1). Used to sample groups with two or more sampled parameters.
double haltonCoordinate(long index, int dim);

}  // namespace jump::planner
