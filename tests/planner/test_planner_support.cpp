#include "planner_test_support.h"

#include "constraints/constraints.h"
#include "jump/leg_kinematics.h"

#include <gtest/gtest.h>

#include <algorithm>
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

PlanOptions lshadeOptions(long budget, uint64_t seed) {
  PlanOptions o;
  o.solver = "lshade";
  o.budget = budget;
  o.seed = seed;
  o.threads = 2;
  o.fitness_mode = config()->mode;
  return o;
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

double minLegGap(const Trajectory& t) {
  const RobotModel& r = robot();
  const PlannerConfig& c = *config();
  const LegKinematics kin(r);
  const double trim = (r.foot_radius + c.shank_radius) / r.shank_link_length;
  struct Geom {
    Vec3 a, b;
    double radius;
  };
  double gap = 1e9;
  for (const TrajectoryFrame& f : t.frames) {
    if (std::all_of(f.contact.begin(), f.contact.end(), [](uint8_t x) { return x != 0; })) continue;
    std::array<std::array<Geom, 3>, kNumLegs> g;
    for (int leg = 0; leg < kNumLegs; ++leg) {
      const Vec3 q(f.q[leg * 3], f.q[leg * 3 + 1], f.q[leg * 3 + 2]);
      const Vec3 hip = kin.hipPitchInBody(leg, q), knee = kin.kneeInBody(leg, q), foot = kin.footInBody(leg, q);
      g[leg] = {Geom{hip, knee, c.thigh_radius}, Geom{knee, foot + trim * (knee - foot), c.shank_radius},
                Geom{foot, foot, r.foot_radius}};
    }
    for (const auto& [a, b] : {std::pair{kFR, kRR}, std::pair{kFL, kRL}, std::pair{kFR, kFL}, std::pair{kRR, kRL}}) {
      if (f.contact[a] && f.contact[b]) continue;
      for (const Geom& ga : g[a])
        for (const Geom& gb : g[b])
          gap = std::min(gap, segmentDistance(ga.a, ga.b, gb.a, gb.b) - ga.radius - gb.radius);
    }
  }
  return gap;
}

}  // namespace jump::planner::test
