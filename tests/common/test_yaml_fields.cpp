// The config reader (jump/yaml_fields.h): fields named by their key path, unknown keys refused in every map read,
// strict numbers and integers, [lower, upper] pairs, lists of maps, every problem in one error naming the file.
#include <gtest/gtest.h>

#include <string>

#include "jump/jump_task_yaml.h"
#include "jump/yaml_fields.h"

namespace jump {
namespace {

// The problems `read` reports for `yaml`, one a line.
template <class Read>
std::string problems(const std::string& yaml, Read read) {
  const YAML::Node root = YAML::Load(yaml);
  YamlFieldReader r("test config", "test.yaml");
  read(r, root);
  std::string out;
  for (const auto& e : r.errors()) out += e + "\n";
  return out;
}

TEST(YamlFieldReader, UnknownKeysAreNamedByTheirPathInEveryMapRead) {
  const std::string p = problems("solver: {population: 3, populaton: 4}\nrate: 1\nextra: 2\n",
                                 [](YamlFieldReader& r, const YAML::Node& root) {
                                   const YAML::Node s = r.section(root, "solver");
                                   r.integer(s, "population", 0, 10);
                                   r.scalar(root, "rate", 0, 10);
                                   r.rejectUnknownKeys();
                                 });
  EXPECT_EQ(p, "unknown key extra\nunknown key solver.populaton\n");
  // A key read in one map does not make it known in another.
  EXPECT_EQ(problems("a: {x: 1}\nb: {x: 1, y: 2}\n",
                     [](YamlFieldReader& r, const YAML::Node& root) {
                       r.scalar(r.section(root, "a"), "y", 0, 10);
                       r.section(root, "b");
                       r.scalar(root["b"], "x", 0, 10);
                       r.rejectUnknownKeys();
                     }),
            "missing field 'a.y'\nunknown key a.x\nunknown key b.y\n");
}

TEST(YamlFieldReader, NumbersAreStrict) {
  for (const char* bad : {"abc", "1.5x", "\"\"", "[1]", "{a: 1}", "0x10"})
    EXPECT_EQ(problems(std::string("s: {v: ") + bad + "}\n",
                       [](YamlFieldReader& r, const YAML::Node& root) { r.scalar(r.section(root, "s"), "v", -10, 10); }),
              "s.v is not a number\n")
        << bad;
  EXPECT_EQ(problems("v: .nan\n", [](YamlFieldReader& r, const YAML::Node& root) { r.scalar(root, "v", 0, 1); }),
            "v = nan outside [0, 1]\n");
  for (const char* bad : {"1.5", "1e3", "abc", "", "+-1", "0x"})
    EXPECT_EQ(problems(std::string("v: ") + bad + "\n",
                       [](YamlFieldReader& r, const YAML::Node& root) { r.integer(root, "v", -1000, 1000); }),
              "v is not an integer\n")
        << bad;
  long long v = 0;
  EXPECT_EQ(problems("v: 0x100\n", [&](YamlFieldReader& r, const YAML::Node& root) { v = r.integer(root, "v", 0, 1000); }), "");
  EXPECT_EQ(v, 256);
  EXPECT_EQ(problems("v: -12\n", [&](YamlFieldReader& r, const YAML::Node& root) { v = r.integer(root, "v", -20, 0); }), "");
  EXPECT_EQ(v, -12);
  EXPECT_EQ(problems("v: 21\n", [](YamlFieldReader& r, const YAML::Node& root) { r.integer(root, "v", 0, 20); }),
            "v = 21 outside [0, 20]\n");
}

TEST(YamlFieldReader, PairsListsAndOptionalFields) {
  EXPECT_EQ(problems("p: [2, 1]\nq: [1, 2, 3]\nr: [[0, 1], [1, 1]]\n",
                     [](YamlFieldReader& r, const YAML::Node& root) {
                       r.pair(root, "p", -5, 5);
                       r.pair(root, "q", -5, 5);
                       r.pairs(root, "r", 2, -5, 5);
                     }),
            "p: lower must be below upper\nq must be a list of 2 numbers\nr[1]: lower must be below upper\n");
  EXPECT_EQ(problems("tasks: [{d: 1}, {d: x}, 3]\n",
                     [](YamlFieldReader& r, const YAML::Node& root) {
                       const YAML::Node tasks = r.sequence(root, "tasks");
                       for (size_t i = 0; i < tasks.size(); ++i)
                         if (const YAML::Node t = r.element(tasks, i)) r.scalar(t, "d", 0, 10);
                     }),
            "tasks[1].d is not a number\ntasks[2] must be a map\n");
  double v = 7;
  EXPECT_EQ(problems("a: 1\n",
                     [&](YamlFieldReader& r, const YAML::Node& root) {
                       if (r.has(root, "b")) v = r.scalar(root, "b", 0, 10);
                       r.has(root, "a");
                       r.rejectUnknownKeys();
                     }),
            "");
  EXPECT_EQ(v, 7) << "an absent optional field keeps its default";
}

TEST(YamlFieldReader, FinishNamesTheFileAndEveryProblem) {
  YamlFieldReader r("test config", "dir/test.yaml");
  r.error("one");
  r.error("two");
  try {
    r.finish();
    FAIL() << "no ConfigError";
  } catch (const ConfigError& e) {
    EXPECT_STREQ(e.what(), "invalid test config dir/test.yaml:\n  - one\n  - two");
  }
}

TEST(ReadTaskFields, FamilyDefaultsObstaclesAndTheirPaths) {
  JumpTask t;
  EXPECT_EQ(problems("t: {family: front_jump, distance: 0.5, obstacles: [{start: 0.2, end: 0.3, height: 0.1}, "
                     "{kind: aerial, start: 0.2, end: 0.3, height: 0.6}]}\n",
                     [&](YamlFieldReader& r, const YAML::Node& root) {
                       EXPECT_TRUE(readTaskFields(r, r.section(root, "t"), &t));
                       r.rejectUnknownKeys();
                     }),
            "");
  EXPECT_EQ(t.family, JumpFamily::kFrontJump);
  EXPECT_EQ(t.distance, 0.5);
  ASSERT_EQ(t.num_obstacles, 2);
  EXPECT_EQ(t.obstacles[0].kind, Obstacle::Kind::kGround);
  EXPECT_EQ(t.obstacles[1].kind, Obstacle::Kind::kAerial);
  EXPECT_EQ(problems("t: {family: moon_jump, distance: 1}\nu: {family: back_flip, obstacles: [{start: 0.1, hight: 1}]}\n",
                     [&](YamlFieldReader& r, const YAML::Node& root) {
                       EXPECT_FALSE(readTaskFields(r, r.section(root, "t"), &t));
                       readTaskFields(r, r.section(root, "u"), &t);
                       r.rejectUnknownKeys();
                     }),
            "t.family: unknown family 'moon_jump'\nmissing field 'u.obstacles[0].end'\n"
            "missing field 'u.obstacles[0].height'\nunknown key u.obstacles[0].hight\n");
}

}  // namespace
}  // namespace jump
