#include "online_plan_function.h"

#include <cstdio>
#include <stdexcept>

#include "jump_planner/online_plan.h"
#include "jump_planner/planner_config.h"
#ifdef JUMP_CTRL_HAVE_SIM
#include "jump_sim/fsm_loop_controller.h"
#include "jump_sim/jump_run.h"
#endif

namespace jump::fsm {
namespace {

struct Cancelled : std::runtime_error {
  Cancelled() : std::runtime_error("cancelled") {}
};

// "" when the plan lands in MuJoCo (the judge of sim_jump and the certification), else why not.
std::string judgeFailure(const OnlinePlanSetup& setup, const JumpTask& task, const Trajectory& plan,
                         double* landing_error_m) {
#ifdef JUMP_CTRL_HAVE_SIM
  using namespace jump::sim;
  auto controller = makeFsmControllerForTrajectory(setup.robot, setup.controller_config, task, plan);
  MujocoPlant plant(setup.robot, loadSimConfig(defaultSimConfigPath()), &task);
  RunOptions opt;
  opt.plan = &plan;
  const JumpMetrics m = runClosedLoop(plant, *controller, task, opt);
  *landing_error_m = m.landing_position_error_m;
  return m.success ? std::string() : "MuJoCo judge: " + m.failure;
#else
  (void)setup, (void)task, (void)plan, (void)landing_error_m;
  return "no MuJoCo judge in this build";
#endif
}

std::unique_ptr<OnlineResult> planRequest(const OnlinePlanSetup& setup,
                                          const std::shared_ptr<const planner::PlannerConfig>& config,
                                          const LibraryIndex& index, const OnlineRequest& req,
                                          OnlineProgress* progress) {
  planner::OnlinePlanOptions opt;
  opt.plan.solver = config->default_solver;
  opt.plan.fitness_mode = config->mode;
  opt.plan.budget = setup.budget;
  opt.plan.threads = 1;  // one planner thread beside the loop
  opt.plan.progress = [progress](const planner::ConvergencePoint& p) {
    if (progress->cancel.load()) throw Cancelled();
    progress->evaluations.store(p.evaluations);
    progress->best_fitness.store(p.best_fitness);
    progress->feasible.store(p.best_tier < 0);
  };
  planner::OnlinePlan plan = planner::planOnline(setup.robot, config, index, req.task, opt);
  auto r = std::make_unique<OnlineResult>();
  progress->evaluations.store(plan.result.evaluations);
  if (!plan.passed) {
    r->message = plan.why;
    return r;
  }
  char text[200];
  std::snprintf(text, sizeof text, "fast checks passed (re-simulation %.1e m, %.1e rad; plausible)",
                plan.result.landing_position_error_m, plan.result.landing_orientation_error_rad);
  r->message = text;
  r->entry = plan.result.toLibraryEntry(req.task, "online_" + std::to_string(req.sequence), "");
  if (setup.judge) {
    double error = 0;
    const std::string failed = judgeFailure(setup, req.task, plan.result.trajectory, &error);
    if (!failed.empty()) {
      r->message = failed;
      return r;
    }
    std::snprintf(text, sizeof text, "; MuJoCo judge landed %.3f m from the target", error);
    r->message += text;
  }
  r->trajectory = std::move(plan.result.trajectory);
  r->passed = true;
  return r;
}

}  // namespace

OnlinePlanFunction makeOnlinePlanFunction(const OnlinePlanSetup& setup) {
#ifndef JUMP_CTRL_HAVE_SIM
  if (setup.judge) throw std::runtime_error("online planning: the MuJoCo judge needs the sim back end in this build");
#endif
  const auto config = planner::loadPlannerConfig(setup.planner_config.empty() ? planner::defaultPlannerConfigPath()
                                                                              : setup.planner_config);
  auto index = std::make_shared<LibraryIndex>();
  if (setup.library) index->entries = setup.library->entries();
  return [setup, config, index](const OnlineRequest& req, OnlineProgress* progress) {
    return planRequest(setup, config, *index, req, progress);
  };
}

}  // namespace jump::fsm
