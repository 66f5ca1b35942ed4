#pragma once
// Shared fixtures of the planner tests: the shipped robot and planner configs, plan options, random designs.
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "jump/robot_model.h"
#include "jump/trajectory.h"
#include "jump_planner/plan.h"
#include "jump_planner/planner_config.h"
#include "formulation/jump_problem.h"

namespace jump::planner::test {

const RobotModel& robot();
std::shared_ptr<const PlannerConfig> config();
// Plan options of the planner tests: L-SHADE, the config's fitness mode, 2 threads.
PlanOptions lshadeOptions(long budget, uint64_t seed);
// Uniform random designs within the problem's bounds.
std::vector<std::vector<double>> randomDesigns(const Problem& p, int n, uint64_t seed);
// The shipped planner config's text (config/planner/default.yaml), to edit into an invalid one.
std::string shippedPlannerConfigText();
// Writes `text` to `file_name` in the test's temp dir, then requires loadPlannerConfig to refuse it with a
// ConfigError naming every one of `expected` (gtest failures otherwise); the file is removed.
void expectPlannerConfigRefused(const std::string& file_name, const std::string& text,
                                const std::vector<std::string>& expected);

// Smallest gap (m) over a trajectory's frames with a foot off the ground between the collision geoms (thigh,
// shank and foot capsules of the planner config's radii) of legs that can meet: front vs rear of a side and
// right vs left of the front and of the rear pair, in 3-D from every leg's own joint angles.
double minLegGap(const Trajectory& t);

}  // namespace jump::planner::test
