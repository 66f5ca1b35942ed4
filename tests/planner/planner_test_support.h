#pragma once
// Shared fixtures of the planner tests: the shipped robot and planner configs, random designs.
#include <memory>
#include <random>
#include <vector>

#include "jump/robot_model.h"
#include "jump_planner/planner_config.h"
#include "jump_problem.h"

namespace jump::planner::test {

const RobotModel& robot();
std::shared_ptr<const PlannerConfig> config();
// Uniform random designs within the problem's bounds.
std::vector<std::vector<double>> randomDesigns(const Problem& p, int n, uint64_t seed);

}  // namespace jump::planner::test
