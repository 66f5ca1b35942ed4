// Robot YAML: the shipped file loads with paper Table I values; a broken file is refused with every
// problem named.
#include <gtest/gtest.h>

#include <fstream>

#include "../support/config_edit.h"
#include "jump/robot_model.h"

namespace jump {
namespace {

TEST(RobotModel, ShippedConfigHasPaperTableOneValues) {
  const RobotModel m = loadRobotModel(defaultRobotConfigPath());
  EXPECT_DOUBLE_EQ(m.mass, 10.4);
  // Cheetah-Software's Mini Cheetah links: legs of 1.238 kg, the trunk carrying the rest of Table I's 10.4 kg.
  EXPECT_NEAR(m.legMass(), 0.54 + 0.634 + 0.064, 1e-12);
  EXPECT_NEAR(m.trunk_mass, 10.4 - 4 * 1.238, 1e-9);
  EXPECT_DOUBLE_EQ(m.abad_link_length, 0.072);
  EXPECT_DOUBLE_EQ(m.thigh_link_length, 0.211);
  EXPECT_DOUBLE_EQ(m.shank_link_length, 0.2);
  EXPECT_DOUBLE_EQ(m.tau_max.maxCoeff(), 24.0);
  EXPECT_EQ(m.hipOffset(kFR), Vec3(0.19, -0.049, 0));
  EXPECT_EQ(m.hipOffset(kRL), Vec3(-0.19, 0.049, 0));
  EXPECT_GT(m.standHeight(), 0.25);
  EXPECT_LT(m.standHeight(), 0.35);
}

TEST(RobotModel, BrokenConfigNamesEveryProblem) {
  const std::string path = ::testing::TempDir() + "/bad_robot.yaml";
  {
    std::ifstream in(defaultRobotConfigPath());
    std::ofstream out(path);
    std::string line;
    while (std::getline(in, line)) {
      if (line.rfind("mass:", 0) == 0) continue;                        // missing field
      if (line.rfind("gear_ratio:", 0) == 0) line = "gear_ratio: [6, 6]";  // wrong shape
      if (line.rfind("friction_coefficient:", 0) == 0) line = "friction_coefficient: -1";
      if (line.rfind("joint_position_min:", 0) == 0) line = "joint_position_min: [-0.6, -2.0, 0.3]";
      if (line.rfind("  shank:", 0) == 0) line = "  shank: {mass: 0.064, com: [0, 0, -0.061], inertia: [1e-6, 1e-6, 6e-6, 0, 0, 0]}";
      if (line.rfind("trunk_size:", 0) == 0) out << "body_inertia: [0.07, 0.26, 0.242]\n";  // a key nobody reads
      out << line << "\n";
    }
  }
  try {
    loadRobotModel(path);
    FAIL() << "accepted a broken config";
  } catch (const ConfigError& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("missing field 'mass'"), std::string::npos) << msg;
    EXPECT_NE(msg.find("gear_ratio must be a list of 3"), std::string::npos) << msg;
    EXPECT_NE(msg.find("friction_coefficient"), std::string::npos) << msg;
    EXPECT_NE(msg.find("ab/ad limits must be symmetric"), std::string::npos) << msg;
    EXPECT_NE(msg.find("leg_links.shank.inertia must be positive definite"), std::string::npos) << msg;
    EXPECT_NE(msg.find("unknown key body_inertia"), std::string::npos) << msg;
  }
}

TEST(RobotModel, AMisspeltKeyIsRefusedByItsPath) {
  test::expectRefusals(defaultRobotConfigPath(), loadRobotModel, {
      {"mass: 10.4", "mass: 10.4\nmas: 10.4", "unknown key mas"},
      {"thigh: {mass: 0.634,", "thigh: {mass: 0.634, mass_: 1,", "unknown key leg_links.thigh.mass_"},
      {"  abad:  {", "  abd: {mass: 1}\n  abad:  {", "unknown key leg_links.abd"}});
}

TEST(RobotModel, ANonNumberIsRefusedNeverZero) {
  test::expectRefusals(defaultRobotConfigPath(), loadRobotModel, {
      {"rotor_inertia: 6.3e-5", "rotor_inertia: small", "rotor_inertia is not a number"},
      {"thigh: {mass: 0.634,", "thigh: {mass: \"\",", "leg_links.thigh.mass is not a number"},
      {"com: [0.0, 0.036, 0.0]", "com: [0.0, 0.036, zero]", "leg_links.abad.com[2] is not a number"}});
}

TEST(RobotModel, MissingFileIsAClearError) {
  EXPECT_THROW(loadRobotModel("/nonexistent/robot.yaml"), ConfigError);
}

}  // namespace
}  // namespace jump
