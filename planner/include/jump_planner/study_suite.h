#pragma once
// A solver-study task suite (config/study/*.yaml): named jump tasks plus the study's default arms,
// seeds and budget (docs/solver-comparison.md).
#include <array>
#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "jump/jump_task.h"
#include "jump_planner/planner_config.h"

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

using TierOrder = std::array<ConstraintGroup, kNumConstraintGroups>;  // lowest priority first

struct StudySuite {
  std::string name;
  std::string description;
  std::vector<StudyTask> tasks;
  StudyDefaults defaults;
  // Named tier orders (YAML `tier_orders: {paper: [contact_force, ...]}`) that an arm's mode selects with
  // a suffix: "de:priority@paper" runs DE under the priority fitness with that order instead of the
  // planner config's.
  std::map<std::string, TierOrder> tier_orders;
};

// "priority@paper" -> {"priority", "paper"}; "priority" -> {"priority", ""}.
std::pair<std::string, std::string> splitModeVariant(const std::string& mode);
// The planner config with the tier order of a mode's variant (none: unchanged). Throws
// std::invalid_argument naming an unknown variant.
PlannerConfig configForMode(const PlannerConfig& base, const StudySuite& suite, const std::string& mode);

// Reads and validates a suite; throws ConfigError listing every problem found (unknown family, invalid
// task, duplicate name, bad default).
StudySuite loadStudySuite(const std::string& path);
// $JUMP_CONFIG_DIR/study/<name>.yaml
std::string studySuitePath(const std::string& name);

}  // namespace jump::planner
