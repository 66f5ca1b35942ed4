// Cost of one leg's inverse kinematics and Jacobian (the planner does both per leg per 1 ms sample).
#include <benchmark/benchmark.h>

#include "jump/leg_kinematics.h"

namespace {

void BM_LegInverseKinematicsAndJacobian(benchmark::State& state) {
  const jump::RobotModel model = jump::loadRobotModel(jump::defaultRobotConfigPath());
  const jump::LegKinematics kin(model);
  const int leg = static_cast<int>(state.range(0));
  jump::Vec3 foot = kin.footInBody(leg, model.standJointAngles(leg));
  jump::Vec3 q;
  double k = 0;
  for (auto _ : state) {
    foot.x() += 1e-9;  // defeat caching
    kin.inverse(leg, foot, &q);
    const jump::Mat3 J = kin.jacobian(leg, q);
    k += J(0, 1);
    benchmark::DoNotOptimize(k);
  }
}
BENCHMARK(BM_LegInverseKinematicsAndJacobian)->DenseRange(0, 3)->ArgName("leg");

void BM_LegForwardKinematics(benchmark::State& state) {
  const jump::RobotModel model = jump::loadRobotModel(jump::defaultRobotConfigPath());
  const jump::LegKinematics kin(model);
  jump::Vec3 q = model.standJointAngles(0);
  for (auto _ : state) {
    q[1] += 1e-9;
    benchmark::DoNotOptimize(kin.footInBody(0, q));
  }
}
BENCHMARK(BM_LegForwardKinematics);

}  // namespace
