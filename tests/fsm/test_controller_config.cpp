// The controller config: the shipped file loads and holds the paper's landing gains; a broken file fails
// once with every problem listed.
#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>

#include "fsm_test_support.h"

namespace jump::fsm {
namespace {

TEST(ControllerConfig, ShippedFileLoadsWithPaperLandingGains) {
  const ControllerConfig c = loadControllerConfig(defaultControllerConfigPath());
  EXPECT_EQ(c.control_rate_hz, 1000.0);
  EXPECT_EQ(c.landing_gains.kp, Vec3(25, 45, 45));
  EXPECT_EQ(c.landing_gains.kd, Vec3(1.5, 2.5, 2.5));
  EXPECT_GT(c.landing_gains_scale, 1.0) << "DESIGN.md section 12: stronger landing gains in MuJoCo";
  EXPECT_NEAR(c.untuck_lead_time, 0.15, 1e-12);
  EXPECT_LT(c.landing_knee, 1.6) << "knees straighter than the stand";
  EXPECT_FALSE(c.allow_uncertified) << "a robot plays only simulator-certified entries unless told otherwise";
  EXPECT_TRUE(validateControllerConfig(c).empty());
}

TEST(ControllerConfig, BrokenFileListsEveryProblem) {
  std::ifstream in(defaultControllerConfigPath());
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  auto replace = [&](const std::string& a, const std::string& b) {
    const size_t p = text.find(a);
    ASSERT_NE(p, std::string::npos) << a;
    text.replace(p, a.size(), b);
  };
  replace("control_rate_hz: 1000", "control_rate_hz: 5");
  replace("blend_duration: 0.3", "blend_duration: abc");
  replace("landing_knee: 1.2", "landing_kne: 1.2");
  replace("flight_gains: {kp: [60, 60, 60], kd: [1.5, 1.5, 1.5]}", "flight_gains: {kp: [60, 60], kd: [1.5, 1.5, 1.5]}");
  const std::string path = ::testing::TempDir() + "/bad_controller.yaml";
  std::ofstream(path) << text;
  try {
    loadControllerConfig(path);
    FAIL() << "must throw";
  } catch (const ConfigError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("control_rate_hz"), std::string::npos) << m;
    EXPECT_NE(m.find("blend_duration is not a number"), std::string::npos) << m;
    EXPECT_NE(m.find("missing field 'landing_knee'"), std::string::npos) << m;
    EXPECT_NE(m.find("unknown key landing_kne"), std::string::npos) << m;
    EXPECT_NE(m.find("flight_gains.kp must be a list of 3"), std::string::npos) << m;
  }
  std::remove(path.c_str());
}

TEST(ControllerConfig, ControllerRefusesAnInvalidConfigBuiltInCode) {
  ControllerConfig c = loadControllerConfig(defaultControllerConfigPath());
  c.untuck_duration = 0.3;  // longer than the lead time
  c.landing_gains.kp = Vec3(-1, 45, 45);
  EXPECT_THROW(JumpController(jump::fsm::testing::robot(), c, nullptr), ConfigError);
  const std::string v = validateControllerConfig(c);
  EXPECT_NE(v.find("untuck_duration"), std::string::npos) << v;
  EXPECT_NE(v.find("landing_gains.kp"), std::string::npos) << v;
}

}  // namespace
}  // namespace jump::fsm
