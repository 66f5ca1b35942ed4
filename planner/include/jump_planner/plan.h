#pragma once
// Planning one jump: the task's problem, its optimisation, and the executable trajectory.
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "jump/library_index.h"
#include "jump/trajectory.h"
#include "jump_planner/optimizer.h"

namespace jump::planner {

// How constraint violations become one scalar (docs/formulation.md):
//  kPriority          paper Eq. 13 / Algorithm 2: sum of 10^k_ij (beta + f_ij) over violated (i, j), else energy
//  kFlatPenalty       energy-free sum of weighted violations while infeasible, else energy
//  kFeasibilityRules  Deb's rules as a scalar: feasible -> energy; infeasible -> offset + total violation
enum class FitnessMode { kPriority, kFlatPenalty, kFeasibilityRules };
const char* fitnessModeName(FitnessMode m);
FitnessMode fitnessModeFromName(const std::string& name);  // throws std::invalid_argument

// Planner configuration (config/planner/default.yaml): tier order, margins, bounds, solver defaults.
// Read once and validated; opaque to callers.
struct PlannerConfig;
std::shared_ptr<const PlannerConfig> loadPlannerConfig(const std::string& path);
std::string defaultPlannerConfigPath();  // $JUMP_CONFIG_DIR/planner/default.yaml

struct PlanOptions {
  std::string solver = "lshade";  // see optimizerNames()
  long budget = 0;                // evaluations; 0 = the config's default
  uint64_t seed = 1;
  int threads = 0;                // 0 = all hardware threads; results do not depend on it
  FitnessMode fitness_mode = FitnessMode::kPriority;
  std::function<void(const ConvergencePoint&)> progress;
  bool keep_infeasible_trajectory = false;  // build the best design's trajectory even when infeasible
  std::vector<std::vector<double>> initial_designs;  // warm start (OptimizerSettings::initial_designs)
};

struct PlanResult {
  bool feasible = false;
  double energy_j = 0;
  long evaluations = 0;
  double seconds = 0;
  std::vector<std::string> violated;       // constraint groups still violated by the best design
  std::vector<std::pair<std::string, double>> group_violation;  // every group's raw violation sum, tier order
  std::vector<double> design;              // best design vector D
  // Designs of the run's feasible trail checked on the fine grid after the best failed there (0: the best
  // passed, or nothing was feasible); the design is then the newest one of the trail that passed.
  int final_check_fallbacks = 0;
  Vec3 phase_durations = Vec3::Zero();     // s, (d1, d2, d3)
  Vec3 touchdown_position_W = Vec3::Zero();  // m, planned CoM at touchdown T3 (feet touching), world
  Trajectory trajectory;                   // 200 Hz frames of all 12 joints (empty when infeasible)
  // Validation: the SRB ODE integrated forward (RK4, 1 ms) from the planned GRFs against the plan.
  double landing_position_error_m = 0;
  double landing_orientation_error_rad = 0;
  OptimizerResult optimizer;               // history, first-feasible figures, stop reason
  std::string solver;
  uint64_t seed = 0;
  // Index record for the library (id and file chosen by the caller).
  LibraryEntry toLibraryEntry(const JumpTask& task, const std::string& id, const std::string& file) const;
};

// planJump's choice of the final design of a run: best_x if `passes` (the 1 ms check), else the newest
// design of the run's feasible trail that passes, checking at most kMaxFinalFallbacks of them (spread back to
// the first feasible one when the trail is longer). The solver study uses the same rule.
constexpr int kMaxFinalFallbacks = 48;
struct FinalDesignChoice {
  const std::vector<double>* design = nullptr;  // best_x or a trail entry; nullptr if the run has no design
  bool passed = false;                          // the chosen design passed (false: best_x, nothing passed)
  int fallbacks = 0;                            // trail designs checked after best_x failed
};
FinalDesignChoice chooseFinalDesign(const OptimizerResult& run, const std::function<bool(const double* x)>& passes);

// The task's optimisation problem on its own (the solver study runs every optimiser on it).
std::unique_ptr<Problem> makeJumpProblem(const RobotModel& robot, std::shared_ptr<const PlannerConfig> config,
                                         const JumpTask& task, FitnessMode mode = FitnessMode::kPriority);

// The evaluation budget planJump uses when PlanOptions::budget is 0: the config's (warm_start.budget for a
// warm-started plan when it is set), times obstacle_swing.budget_factor for planar tasks with obstacles or a
// raised landing surface.
long defaultBudget(const PlannerConfig& config, const JumpTask& task, bool warm_start = false);

// Warm start from a library: `count` designs, for a task the library does not hold first the two nearest
// entries' designs interpolated (or extrapolated) at the task's place on the line between them, then the optimal
// designs of the feasible entries nearest the task (same family and obstacle layout; normalised task features
// with the selector's scales, docs/library.md), nearest first, ties by id. Entries whose design is not of
// `dimension` (another problem layout) are skipped.
std::vector<std::vector<double>> warmStartDesigns(const LibraryIndex& index, const JumpTask& task, int dimension,
                                                  int count);

// Plans one jump. Throws std::invalid_argument for an invalid task or option.
PlanResult planJump(const RobotModel& robot, std::shared_ptr<const PlannerConfig> config, const JumpTask& task,
                    const PlanOptions& options);

}  // namespace jump::planner
