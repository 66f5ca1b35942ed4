#pragma once
// Planning a task the library does not hold, on the robot (jump_ctrl online_planning, sim_jump --online):
// warm-started from the library's nearest entries, then the fast checks a plan must pass before it is played
// (docs/library.md, "Online planning").
#include <memory>
#include <string>
#include <vector>

#include "jump/library_index.h"
#include "jump/robot_model.h"
#include "jump_planner/plan.h"

namespace jump::planner {

// The warm-start designs of `library` for `task` in the layout of the problem planJump builds for it
// (warmStartDesigns with that problem's dimension): what `jump_planner plan --warm-start` seeds with.
std::vector<std::vector<double>> libraryWarmStart(const RobotModel& robot, std::shared_ptr<const PlannerConfig> config,
                                                  const LibraryIndex& library, const JumpTask& task,
                                                  FitnessMode mode, int count);

// The fast checks: the RK4 re-simulation of the planned forces in the planner's model reaches the planned
// touchdown within these, and the trajectory is plausible for the robot (checkTrajectoryPlausible).
struct FastCheckLimits {
  double max_position_error_m = 0.01;
  double max_orientation_error_rad = 0.0175;  // 1 deg
};

struct OnlinePlanOptions {
  PlanOptions plan;           // solver, budget, seed, threads, progress; initial_designs are filled here
  int warm_start_count = 0;  // nearest entries that seed the population (0 = the config's warm_start.count)
  FastCheckLimits limits;
};

struct OnlinePlan {
  PlanResult result;
  int warm_start_designs = 0;  // library designs the population started from
  bool passed = false;         // feasible and through the fast checks: may be played (or judged first)
  std::string why;             // when !passed: infeasible (the violated groups) or the check that failed
};

// Plans `task` from `library`'s warm start and runs the fast checks. Throws std::invalid_argument for an
// invalid task or option (as planJump).
OnlinePlan planOnline(const RobotModel& robot, std::shared_ptr<const PlannerConfig> config, const LibraryIndex& library,
                      const JumpTask& task, const OnlinePlanOptions& options);

}  // namespace jump::planner
