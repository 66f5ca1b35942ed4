// The controller config: the shipped file loads and holds the paper's landing gains; a broken file fails
// once with every problem listed.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>

#include "../support/config_edit.h"
#include "fsm_test_support.h"
#include "jump_fsm/leg_controller.h"

namespace jump::fsm {
namespace {

TEST(ControllerConfig, ShippedFileLoadsWithPaperLandingGainsWithinTheMotorLimits) {
  const ControllerConfig c = loadControllerConfig(defaultControllerConfigPath());
  EXPECT_EQ(c.control_rate_hz, 1000.0);
  EXPECT_EQ(c.landing_gains.kp, Vec3(25, 45, 45));
  // The paper's kd diag(1.5, 2.5, 2.5) except the hip: 2.5 x scale would exceed the hip motor's KD_MAX 5.
  EXPECT_EQ(c.landing_gains.kd, Vec3(1.5, 1.65, 2.5));
  EXPECT_EQ(c.max_kd, Vec3(5.0, 5.0, 12.0)) << "KD_MAX 5 at the motor, x 1.555^2 at the knee";
  EXPECT_EQ(c.max_kp, Vec3(500.0, 500.0, 1209.0)) << "KP_MAX 500 at the motor, x 1.555^2 at the knee";
  EXPECT_GT(c.landing_gains_scale, 1.0) << "stronger landing gains than the paper's (docs/controller.md)";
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

TEST(ControllerConfig, AMisspeltKeyInsideASectionIsRefusedByItsPath) {
  const auto load = [](const std::string& p) { loadControllerConfig(p); };
  const std::string shipped = defaultControllerConfigPath();
  std::string m = test::refusalAfterEdit(shipped, "  velocity_gain:", "  velocity_gian:", load);
  EXPECT_NE(m.find("unknown key stance_feedback.velocity_gian"), std::string::npos) << m;
  m = test::refusalAfterEdit(shipped, "max_foot_force: 40.0", "max_foot_force: forty", load);
  EXPECT_NE(m.find("stance_feedback.max_foot_force is not a number"), std::string::npos) << m;
}

TEST(ControllerConfig, SelectorAccuracyBandShippedAndValidated) {
  const ControllerConfig c = loadControllerConfig(defaultControllerConfigPath());
  EXPECT_EQ(c.selector_accuracy_distance, 0.02);
  EXPECT_NEAR(c.selector_accuracy_rotation, 2 * M_PI / 180, 1e-6);
  EXPECT_EQ(c.selector_accuracy_height, 0.01);
  EXPECT_EQ(c.selector_accuracy_position, 0.02);
  std::ifstream in(defaultControllerConfigPath());
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const std::string key = "selector_accuracy_height: 0.01";
  const size_t p = text.find(key);
  ASSERT_NE(p, std::string::npos);
  text.replace(p, key.size(), "selector_accuracy_height: -0.01");
  const std::string path = ::testing::TempDir() + "/bad_accuracy.yaml";
  std::ofstream(path) << text;
  try {
    loadControllerConfig(path);
    FAIL() << "a negative accuracy must be refused";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("selector_accuracy_height"), std::string::npos) << e.what();
  }
  std::remove(path.c_str());
  ControllerConfig d = c;
  d.selector_accuracy_rotation = std::nan("");
  EXPECT_NE(validateControllerConfig(d).find("selector_accuracy"), std::string::npos);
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

TEST(ControllerConfig, AGainAboveItsJointLimitIsRefusedNamingTheJoint) {
  ControllerConfig c = loadControllerConfig(defaultControllerConfigPath());
  c.landing_gains.kd = Vec3(1.5, 2.5, 2.5);  // the paper's, x landing_gains_scale 3: hip 7.5 > 5
  const std::string v = validateControllerConfig(c);
  EXPECT_NE(v.find("landing_gains.kd * scale hip 7.5"), std::string::npos) << v;
  EXPECT_EQ(v.find("landing_gains.kd * scale knee"), std::string::npos) << "7.5 is within the knee's 12: " << v;
  EXPECT_THROW(JumpController(jump::fsm::testing::robot(), c, nullptr), ConfigError);
}

TEST(ControllerConfig, TheGainClampIsPerJoint) {
  const ControllerConfig c = loadControllerConfig(defaultControllerConfigPath());
  LegController legs(jump::fsm::testing::robot(), c);
  RobotSensors s;
  s.q = jump::fsm::testing::robot().standJointVector();
  legs.updateData(s);
  for (auto& cmd : legs.commands) {
    cmd.qDes = Vec3(0.0, -0.8, 1.6);
    cmd.kpJoint = Mat3::Identity() * 2000.0;
    cmd.kdJoint = Mat3::Identity() * 7.5;
  }
  JointCommands out;
  ASSERT_TRUE(legs.updateCommand(&out));
  for (int leg = 0; leg < kNumLegs; ++leg) {
    EXPECT_DOUBLE_EQ(out.kd[leg * 3 + kAbad], 5.0);
    EXPECT_DOUBLE_EQ(out.kd[leg * 3 + kHip], 5.0) << "the hip motor's KD_MAX";
    EXPECT_DOUBLE_EQ(out.kd[leg * 3 + kKnee], 7.5) << "within the knee's 12 (belt 1.555)";
    EXPECT_DOUBLE_EQ(out.kp[leg * 3 + kHip], 500.0);
    EXPECT_DOUBLE_EQ(out.kp[leg * 3 + kKnee], 1209.0);
  }
}

}  // namespace
}  // namespace jump::fsm
