#pragma once
// A solver-study task suite (config/study/*.yaml): named jump tasks plus the study's default arms,
// seeds and budget (docs/solver-comparison.md).
#include <cstdint>
#include <string>
#include <vector>

#include "jump/jump_task.h"

namespace jump::planner {

struct StudyTask {
  std::string name;  // unique within the suite, used in the CSV and the tables
  JumpTask task;
};

// What `jump_planner compare --suite FILE` runs when the command line does not say otherwise.
struct StudyDefaults {
  std::vector<std::string> solvers;  // optimizer names; "all" = every known optimizer
  std::vector<std::string> modes{"priority"};  // fitness modes (fitnessModeName), crossed with solvers
  std::vector<std::string> arms;     // extra "solver:mode" arms (e.g. the fitness ablation on one DE)
  int seeds = 25;
  uint64_t first_seed = 1;
  long budget = 60000;
};

struct StudySuite {
  std::string name;
  std::string description;
  std::vector<StudyTask> tasks;
  StudyDefaults defaults;
};

// Reads and validates a suite; throws ConfigError listing every problem found (unknown family, invalid
// task, duplicate name, bad default).
StudySuite loadStudySuite(const std::string& path);
// $JUMP_CONFIG_DIR/study/<name>.yaml
std::string studySuitePath(const std::string& name);

}  // namespace jump::planner
