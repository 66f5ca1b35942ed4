#include "planner_test_support.h"

namespace jump::planner::test {

const RobotModel& robot() {
  static const RobotModel r = loadRobotModel(defaultRobotConfigPath());
  return r;
}

std::shared_ptr<const PlannerConfig> config() {
  static const auto c = loadPlannerConfig(defaultPlannerConfigPath());
  return c;
}

std::vector<std::vector<double>> randomDesigns(const Problem& p, int n, uint64_t seed) {
  std::mt19937_64 gen(seed);
  std::vector<std::vector<double>> xs(n, std::vector<double>(p.dimension()));
  for (auto& x : xs)
    for (int j = 0; j < p.dimension(); ++j)
      x[j] = std::uniform_real_distribution<double>(p.lowerBounds()[j], p.upperBounds()[j])(gen);
  return xs;
}

}  // namespace jump::planner::test
