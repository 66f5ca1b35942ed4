// The design layouts number their variables 0..dim-1 once each, and TaskSetup fills the bounds by name.
#include <gtest/gtest.h>

#include <algorithm>

#include "formulation/jump_model.h"
#include "jump/showcase_tasks.h"
#include "planner_test_support.h"

namespace jump::planner {
namespace {

std::vector<int> entries(const DesignLayout& L) {
  std::vector<int> all = {L.d1, L.d2, L.d3, L.u1, L.z1, L.th1, L.du1, L.dz1, L.dth1, L.du3, L.dz3, L.dth3,
                          L.tuck, L.a1u, L.a1z, L.a2u, L.a2z, L.a1th, L.tuck_rear, L.hip_tuck_front,
                          L.hip_tuck_rear, L.lead_front, L.lead_rear};
  all.erase(std::remove(all.begin(), all.end(), DesignLayout::kAbsent), all.end());
  std::sort(all.begin(), all.end());
  return all;
}

void expectPermutation(const DesignLayout& L, int dim) {
  EXPECT_EQ(L.dim, dim);
  const std::vector<int> all = entries(L);
  ASSERT_EQ(static_cast<int>(all.size()), dim);
  for (int i = 0; i < dim; ++i) EXPECT_EQ(all[i], i);
}

TEST(DesignLayout, EveryVariableHasOneIndexInEachLayout) {
  expectPermutation(DesignLayout::planar(false), 18);
  expectPermutation(DesignLayout::planar(true), 23);
  expectPermutation(DesignLayout::yaw(), 10);
  EXPECT_FALSE(DesignLayout::yaw().hasShapes());
  EXPECT_FALSE(DesignLayout::has(DesignLayout::yaw().u1));
  EXPECT_FALSE(DesignLayout::planar(false).hasObstacleSwing());
  EXPECT_TRUE(DesignLayout::planar(true).hasObstacleSwing());
}

TEST(DesignLayout, TaskSetupBoundsFollowTheLayout) {
  const auto cfg = test::config();
  const std::vector<JumpTask> tasks = {defaultTask(JumpFamily::kBackFlip), defaultTask(JumpFamily::kYawSpin),
                                       *showcaseTask("desk_27cm"), *showcaseTask("window_30cm")};
  for (const JumpTask& task : tasks) {
    const TaskSetup s(test::robot(), *cfg, task);
    const DesignLayout& L = s.layout;
    const bool swing = task.num_obstacles > 0 || task.landing_height > 0;
    EXPECT_EQ(L.dim, task.family == JumpFamily::kYawSpin ? 10 : swing ? 23 : 18);
    ASSERT_EQ(static_cast<int>(s.lower.size()), L.dim);
    const DesignBounds& b = cfg->boundsFor(task.family, task.distance, s.obstacle_swing, s.over_obstacle);
    EXPECT_EQ(s.lower[L.d2], b.d[1][0]);
    const std::vector<int> s1 = L.state1();
    EXPECT_EQ(s.upper[L.dz1], b.s1[std::find(s1.begin(), s1.end(), L.dz1) - s1.begin()][1]);
    EXPECT_EQ(s.upper[L.dth3], b.touchdown.back()[1]);
    EXPECT_EQ(s.upper[L.tuck], b.tuck[1]);
    if (L.hasMomentShape()) {
      EXPECT_EQ(s.lower[L.a1th], b.shape_rotation[0]);
    }
    if (L.hasObstacleSwing()) {
      const Bound& lead = s.over_obstacle ? cfg->over_untuck_lead : cfg->obstacle_untuck_lead;
      EXPECT_EQ(s.upper[L.lead_rear], lead[1]);
    }
  }
}

}  // namespace
}  // namespace jump::planner
