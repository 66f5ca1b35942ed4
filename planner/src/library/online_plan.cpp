// Online planning: warm start from the library, plan, fast checks (jump_planner/online_plan.h).
#include "jump_planner/online_plan.h"

#include <cstdio>

#include "jump_planner/planner_config.h"

#include "jump/trajectory_plausibility.h"

namespace jump::planner {

std::vector<std::vector<double>> libraryWarmStart(const RobotModel& robot, std::shared_ptr<const PlannerConfig> config,
                                                  const LibraryIndex& library, const JumpTask& task,
                                                  FitnessMode mode, int count) {
  const int designs = count > 0 ? count : config->warm_count;
  const int dimension = makeJumpProblem(robot, std::move(config), task, mode)->dimension();
  return warmStartDesigns(library, task, dimension, designs);
}

namespace {

// "" when the plan passes the fast checks, else which failed.
std::string fastCheckFailure(const PlanResult& r, const RobotModel& robot, const FastCheckLimits& limits) {
  char buf[160];
  if (!(r.landing_position_error_m <= limits.max_position_error_m)) {
    std::snprintf(buf, sizeof buf, "re-simulation lands %.4f m from the plan (limit %.4f m)",
                  r.landing_position_error_m, limits.max_position_error_m);
    return buf;
  }
  if (!(r.landing_orientation_error_rad <= limits.max_orientation_error_rad)) {
    std::snprintf(buf, sizeof buf, "re-simulation lands %.4f rad from the plan (limit %.4f rad)",
                  r.landing_orientation_error_rad, limits.max_orientation_error_rad);
    return buf;
  }
  std::string why;
  if (!checkTrajectoryPlausible(r.trajectory, robot, &why)) return "implausible trajectory: " + why;
  return {};
}

}  // namespace

OnlinePlan planOnline(const RobotModel& robot, std::shared_ptr<const PlannerConfig> config, const LibraryIndex& library,
                      const JumpTask& task, const OnlinePlanOptions& options) {
  OnlinePlan out;
  PlanOptions opt = options.plan;
  opt.initial_designs = libraryWarmStart(robot, config, library, task, opt.fitness_mode, options.warm_start_count);
  out.warm_start_designs = static_cast<int>(opt.initial_designs.size());
  out.result = planJump(robot, std::move(config), task, opt);
  if (!out.result.feasible) {
    out.why = "no feasible plan after " + std::to_string(out.result.evaluations) + " evaluations; still violated:";
    for (const std::string& g : out.result.violated) out.why += " " + g;
    return out;
  }
  out.why = fastCheckFailure(out.result, robot, options.limits);
  out.passed = out.why.empty();
  return out;
}

}  // namespace jump::planner
