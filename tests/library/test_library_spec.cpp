// Library specs: the shipped specs expand to the intended task sets; ids and seeds are deterministic; bad
// specs are refused with every problem listed.
#include <gtest/gtest.h>

#include <cmath>

#include <array>
#include <map>
#include <set>
#include <string>
#include <vector>

#include "../support/config_edit.h"
#include "jump_planner/library_spec.h"
#include "jump/config_dir.h"

namespace jump::planner {
namespace {

const std::string kConfig = ::jump::configDir();

TEST(LibrarySpec, SmallSpecCoversEveryFamilyAndTheShowcases) {
  const LibrarySpec spec = loadLibrarySpec(kConfig + "/library/small.yaml");
  EXPECT_GE(spec.tasks.size(), 30u);
  EXPECT_LE(spec.tasks.size(), 60u);
  std::set<JumpFamily> families;
  for (const auto& t : spec.tasks) families.insert(t.task.family);
  EXPECT_EQ(families.size(), static_cast<size_t>(kNumFamilies));
  std::map<std::string, const LibraryTaskSpec*> by_id;
  for (const auto& t : spec.tasks) by_id[t.id] = &t;
  ASSERT_TRUE(by_id.count("showcase_back_flip"));
  EXPECT_EQ(by_id["showcase_back_flip"]->task.family, JumpFamily::kBackFlip);
  EXPECT_DOUBLE_EQ(by_id["showcase_back_flip"]->task.rotation, -2 * M_PI);  // nose up and over
  ASSERT_TRUE(by_id.count("showcase_left_flip_over_27cm"));
  const JumpTask& lf = by_id["showcase_left_flip_over_27cm"]->task;
  EXPECT_LT(lf.rotation, 0);  // left flip: right side rises (negative roll)
  EXPECT_GT(lf.distance, 0);  // lands to the left (+y)
  ASSERT_EQ(lf.num_obstacles, 1);
  EXPECT_DOUBLE_EQ(lf.obstacles[0].height, 0.27);
  ASSERT_TRUE(by_id.count("showcase_window_30cm"));
  EXPECT_EQ(by_id["showcase_window_30cm"]->task.num_obstacles, 2);
  ASSERT_TRUE(by_id.count("showcase_desk_27cm"));
  EXPECT_DOUBLE_EQ(by_id["showcase_desk_27cm"]->task.landing_height, 0.27);
}

TEST(LibrarySpec, SmallSpecHoldsEveryFamilysDefaultTaskWithinTheSelectorsAccuracy) {
  // `sim_jump --family F` and `jump_cmd jump F` ask for the family's default task: the small library holds it
  // within the controller's selector accuracy (config/controller: 2 cm, 2 deg; the yaw spin's pi is 3.142).
  const LibrarySpec spec = loadLibrarySpec(kConfig + "/library/small.yaml");
  for (int f = 0; f < kNumFamilies; ++f) {
    const JumpTask want = defaultTask(static_cast<JumpFamily>(f));
    bool held = false;
    for (const auto& t : spec.tasks)
      held = held || (t.task.family == want.family && std::abs(t.task.distance - want.distance) < 0.02 &&
                      std::abs(t.task.rotation - want.rotation) < 0.0349 && t.task.num_obstacles == 0 &&
                      t.task.landing_height == 0);
    EXPECT_TRUE(held) << describeTask(want);
  }
}

TEST(LibrarySpec, FullSpecHasAboutAThousandTasksWithGroundObstaclesFiveToThirtyFiveCm) {
  const LibrarySpec spec = loadLibrarySpec(kConfig + "/library/full.yaml");
  EXPECT_GE(spec.tasks.size(), 900u);
  EXPECT_LE(spec.tasks.size(), 1100u);
  double lo = 1, hi = 0;
  int yaw_with_obstacles = 0;
  for (const auto& t : spec.tasks) {
    for (int i = 0; i < t.task.num_obstacles; ++i) {
      const Obstacle& o = t.task.obstacles[i];
      if (o.kind != Obstacle::Kind::kGround) continue;
      lo = std::min(lo, o.height);
      hi = std::max(hi, o.height);
      // Between take-off and landing along the axis.
      EXPECT_GT(o.start * t.task.distance, 0) << t.id;
    }
    if (t.task.family == JumpFamily::kYawSpin && t.task.num_obstacles > 0) ++yaw_with_obstacles;
  }
  EXPECT_GE(lo, 0.05 - 1e-12);
  EXPECT_LE(hi, 0.35 + 1e-12);
  EXPECT_LT(lo, 0.07);  // the range is actually covered
  EXPECT_GT(hi, 0.33);
  EXPECT_EQ(yaw_with_obstacles, 0);
}

TEST(LibrarySpec, ExpansionIsDeterministicAndSeedsDiffer) {
  const LibrarySpec a = loadLibrarySpec(kConfig + "/library/small.yaml");
  const LibrarySpec b = loadLibrarySpec(kConfig + "/library/small.yaml");
  ASSERT_EQ(a.tasks.size(), b.tasks.size());
  std::set<uint64_t> seeds;
  for (size_t i = 0; i < a.tasks.size(); ++i) {
    EXPECT_EQ(a.tasks[i].id, b.tasks[i].id);
    EXPECT_EQ(a.tasks[i].seed, b.tasks[i].seed);
    EXPECT_EQ(a.tasks[i].task.distance, b.tasks[i].task.distance);
    seeds.insert(a.tasks[i].seed);
  }
  EXPECT_EQ(seeds.size(), a.tasks.size());
  EXPECT_EQ(taskSeed(1, "x"), taskSeed(1, "x"));
  EXPECT_NE(taskSeed(1, "x"), taskSeed(2, "x"));
}

TEST(LibrarySpec, OneSampledParameterGivesAnEvenGridWithBothEnds) {
  const LibrarySpec s = parseLibrarySpec(R"(
format: jump_library_spec
version: 1
name: t
budget: 100
groups:
  - {name: fj, family: front_jump, count: 3, distance: [0.2, 0.6]}
  - name: win
    family: front_jump
    count: 4
    distance: [0.7, 0.9]
    window: {height: [0.1, 0.3], opening: 0.45, center_fraction: 0.5, width: 0.06}
    budget_factor: 2.5
)");
  ASSERT_EQ(s.tasks.size(), 7u);
  EXPECT_EQ(s.tasks[0].id, "fj_000");
  EXPECT_DOUBLE_EQ(s.tasks[0].task.distance, 0.2);
  EXPECT_DOUBLE_EQ(s.tasks[1].task.distance, 0.4);
  EXPECT_DOUBLE_EQ(s.tasks[2].task.distance, 0.6);
  EXPECT_EQ(s.tasks[0].budget, 100);
  for (size_t i = 3; i < 7; ++i) {
    const JumpTask& t = s.tasks[i].task;
    EXPECT_EQ(s.tasks[i].budget, 250);
    ASSERT_EQ(t.num_obstacles, 2);
    EXPECT_EQ(t.obstacles[0].kind, Obstacle::Kind::kGround);
    EXPECT_EQ(t.obstacles[1].kind, Obstacle::Kind::kAerial);
    EXPECT_NEAR(t.obstacles[1].height - t.obstacles[0].height, 0.45, 1e-9);  // the opening
    EXPECT_EQ(t.obstacles[0].start, t.obstacles[1].start);
    EXPECT_NEAR(t.obstacles[0].end - t.obstacles[0].start, 0.06, 1e-9);
    EXPECT_NEAR((t.obstacles[0].start + t.obstacles[0].end) / 2, t.distance / 2, 1.5e-3);
    EXPECT_GE(t.distance, 0.7);
    EXPECT_LE(t.distance, 0.9);
  }
}

TEST(LibrarySpec, EveryProblemIsListedOnce) {
  try {
    parseLibrarySpec(R"(
format: jump_library_spec
version: 1
name: bad
budget: 0
colour: blue
groups:
  - {name: a, family: moon_walk, count: 2, distance: [0.2, 0.4]}
  - {name: b, family: back_flip, count: 1, rotation: 1.0}
  - {name: c, family: front_jump, count: 3}
tasks:
  - {id: t1, family: yaw_spin, rotation: 0}
  - {id: t1, family: front_jump, distance: 0.3}
)");
    FAIL() << "bad spec accepted";
  } catch (const ConfigError& e) {
    const std::string m = e.what();
    for (const char* want : {"budget", "unknown key colour", "unknown or missing family 'moon_walk'",
                             "no parameter is a range", "duplicate id", "yaw_spin needs a non-zero rotation"})
      EXPECT_NE(m.find(want), std::string::npos) << "missing '" << want << "' in:\n" << m;
  }
}

TEST(LibrarySpec, AMisspeltKeyIsRefusedByItsPath) {
  jump::test::expectRefusals(kConfig + "/library/small.yaml", loadLibrarySpec, {
      {"seed: 20220725", "sead: 20220725", "unknown key sead"},
      {"budget_factor: 2}", "budget_factr: 2}", "unknown key groups[0].budget_factr"},
      {"desk: {height: [0.10, 0.20], edge_before_landing: 0.25}", "desk: {height: [0.10, 0.20], edge_before_landing: 0.25, hight: 1}",
       "unknown key groups[15].desk.hight"},
      {"window: {height: [0.05, 0.15], opening", "window: {height: [0.05, 0.15], openin: 1, opening",
       "unknown key groups[14].window.openin"},
      {"{id: showcase_back_flip, preset: back_flip,", "{id: showcase_back_flip, preset: back_flip, seed: 3,",
       "unknown key tasks[7].seed"}});
}

TEST(LibrarySpec, ANonNumberIsRefusedNeverZero) {
  jump::test::expectRefusals(kConfig + "/library/small.yaml", loadLibrarySpec, {
      {"budget: 30000", "budget: 3e4", "budget is not an integer"},
      {"count: 3, distance: [0.3, 0.55]", "count: 3, distance: [0.3, far]", "groups[0].distance must be a list of 2 numbers"},
      {"budget_factor: 2}", "budget_factor: double}", "groups[0].budget_factor is not a number"},
      {"edge_before_landing: 0.25}", "edge_before_landing: .nan}", "groups[15].desk.edge_before_landing = nan outside"}});
}

TEST(LibrarySpec, InvalidGeneratedTasksAreRefused) {
  // A back flip with a positive pitch is a front flip: the sign convention is enforced.
  EXPECT_THROW(parseLibrarySpec(R"(
format: jump_library_spec
version: 1
name: t
budget: 10
groups:
  - {name: bf, family: back_flip, count: 2, rotation: 6.283, distance: [0, 0.1]}
)"),
               ConfigError);
}

}  // namespace
}  // namespace jump::planner
