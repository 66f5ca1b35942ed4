// The library builder's production planner: planJump with the spec's robot model and planner config.
#include <memory>

#include "jump/robot_model.h"
#include "jump_planner/library_builder.h"
#include "jump_planner/plan.h"

namespace jump::planner {

TaskPlanner makeJumpTaskPlanner(const LibrarySpec& spec) {
  // Loaded once, shared read-only by every worker thread.
  auto robot = std::make_shared<const RobotModel>(loadRobotModel(spec.robot_path));
  std::shared_ptr<const PlannerConfig> config = loadPlannerConfig(spec.planner_config_path);
  return [robot, config](const LibraryTaskSpec& t, long budget, int threads) {
    PlanOptions o;
    o.solver = t.solver;
    o.budget = budget;
    o.seed = t.seed;
    o.threads = threads;
    PlanResult r = planJump(*robot, config, t.task, o);
    TaskPlanOutcome out;
    out.entry = r.toLibraryEntry(t.task, t.id, "");
    out.trajectory = std::move(r.trajectory);
    return out;
  };
}

std::vector<std::string> tasksThePlannerRefuses(const LibrarySpec& spec) {
  const RobotModel robot = loadRobotModel(spec.robot_path);
  std::shared_ptr<const PlannerConfig> config = loadPlannerConfig(spec.planner_config_path);
  std::vector<std::string> refused;
  for (const LibraryTaskSpec& t : spec.tasks) {
    try {
      makeJumpProblem(robot, config, t.task);
    } catch (const std::invalid_argument& e) {
      refused.push_back(t.id + " (" + describeTask(t.task) + "): " + e.what());
    }
  }
  return refused;
}

}  // namespace jump::planner
