#include "planner_test_support.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <iterator>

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

std::string shippedPlannerConfigText() {
  std::ifstream in(defaultPlannerConfigPath());
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

void expectPlannerConfigRefused(const std::string& file_name, const std::string& text,
                                const std::vector<std::string>& expected) {
  const std::string path = testing::TempDir() + "/" + file_name;
  std::ofstream(path) << text;
  try {
    loadPlannerConfig(path);
    ADD_FAILURE() << "accepted the invalid config " << path;
  } catch (const ConfigError& e) {
    const std::string msg = e.what();
    for (const std::string& x : expected) EXPECT_NE(msg.find(x), std::string::npos) << x << " not in: " << msg;
  }
  std::remove(path.c_str());
}

}  // namespace jump::planner::test
