// The controller config: the shipped file loads and holds the paper's landing gains; a broken file fails
// once with every problem listed. The task classes (classifyTask) and their profiles.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>

#include "../support/config_edit.h"
#include "fsm_test_support.h"
#include "jump/showcase_tasks.h"
#include "jump_fsm/leg_controller.h"
#include "jump_fsm/task_profile.h"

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

JumpTask withObstacle(JumpTask task, Obstacle::Kind kind, double start, double end, double height) {
  Obstacle o;
  o.kind = kind;
  o.start = start;
  o.end = end;
  o.height = height;
  EXPECT_TRUE(task.addObstacle(o));
  return task;
}

JumpTask onDesk(JumpTask task, double height, double edge) {
  task.landing_height = height;
  task.landing_surface_start = edge;
  return task;
}

TEST(TaskClass, RepresentativeTasksTakeOneClassEach) {
  using K = Obstacle::Kind;
  const JumpTask front = defaultTask(JumpFamily::kFrontJump), left = defaultTask(JumpFamily::kLeftJump);
  const JumpTask back_flip = defaultTask(JumpFamily::kBackFlip), left_flip = defaultTask(JumpFamily::kLeftFlip);
  EXPECT_EQ(classifyTask(front), TaskClass::kJump);
  EXPECT_EQ(classifyTask(defaultTask(JumpFamily::kYawSpin)), TaskClass::kJump);
  EXPECT_EQ(classifyTask(defaultTask(JumpFamily::kRearJump)), TaskClass::kJump);
  EXPECT_EQ(classifyTask(withObstacle(front, K::kAerial, 0.08, 0.28, 0.63)), TaskClass::kJumpUnderBar);
  EXPECT_EQ(classifyTask(withObstacle(left, K::kAerial, 0.08, 0.28, 0.63)), TaskClass::kJumpUnderBar);
  EXPECT_EQ(classifyTask(withObstacle(front, K::kGround, 0.1, 0.2, 0.1)), TaskClass::kJumpOverObstacle);
  // The window: a bar above a wall; the wall decides.
  const JumpTask window = withObstacle(withObstacle(front, K::kGround, 0.3, 0.35, 0.2), K::kAerial, 0.3, 0.35, 0.5);
  EXPECT_EQ(classifyTask(window), TaskClass::kJumpOverObstacle);
  EXPECT_EQ(classifyTask(withObstacle(left, K::kGround, 0.19, 0.23, 0.08)), TaskClass::kSideJumpOverObstacle);
  // A desk decides over every obstacle.
  EXPECT_EQ(classifyTask(onDesk(front, 0.27, 0.3)), TaskClass::kJumpOntoDesk);
  EXPECT_EQ(classifyTask(onDesk(withObstacle(front, K::kGround, 0.1, 0.2, 0.1), 0.2, 0.3)), TaskClass::kJumpOntoDesk);
  EXPECT_EQ(classifyTask(back_flip), TaskClass::kFlip);
  EXPECT_EQ(classifyTask(withObstacle(back_flip, K::kAerial, -0.3, -0.1, 0.8)), TaskClass::kFlip);
  EXPECT_EQ(classifyTask(withObstacle(left_flip, K::kGround, 0.1, 0.2, 0.1)), TaskClass::kFlipOverObstacle);
  EXPECT_EQ(classifyTask(withObstacle(defaultTask(JumpFamily::kFrontFlip), K::kGround, 0.1, 0.2, 0.1)),
            TaskClass::kFlipOverObstacle);
  EXPECT_EQ(classifyTask(onDesk(withObstacle(left_flip, K::kGround, 0.1, 0.2, 0.1), 0.2, 0.3)),
            TaskClass::kFlipOntoDesk);
}

TEST(TaskClass, ShowcaseTasksAndEveryFamily) {
  EXPECT_EQ(classifyTask(*showcaseTask("back_flip")), TaskClass::kFlip);
  EXPECT_EQ(classifyTask(*showcaseTask("left_flip_over_27cm")), TaskClass::kFlipOverObstacle);
  EXPECT_EQ(classifyTask(*showcaseTask("window_30cm")), TaskClass::kJumpOverObstacle);
  EXPECT_EQ(classifyTask(*showcaseTask("desk_27cm")), TaskClass::kJumpOntoDesk);
  for (int f = 0; f < kNumFamilies; ++f) {
    const JumpTask t = defaultTask(static_cast<JumpFamily>(f));
    EXPECT_EQ(classifyTask(t), isFlip(t.family) ? TaskClass::kFlip : TaskClass::kJump) << familyName(t.family);
  }
}

TEST(ControllerConfig, ShippedTaskProfilesRaiseTheTrailingFeetOfFlipsAndJumpsUnderABarOnly) {
  const ControllerConfig c = loadControllerConfig(defaultControllerConfigPath());
  for (int i = 0; i < kNumTaskClasses; ++i) {
    const TaskClass k = static_cast<TaskClass>(i);
    const TaskProfile& p = c.profile(k);
    const bool flip = k == TaskClass::kFlip || k == TaskClass::kFlipOverObstacle || k == TaskClass::kFlipOntoDesk;
    EXPECT_TRUE(p.use_plan_flight) << taskClassName(k);
    EXPECT_EQ(p.trailing_feet_raise > 0, flip || k == TaskClass::kJumpUnderBar) << taskClassName(k);
    EXPECT_EQ(p.attitude_lead_time > 0, flip) << taskClassName(k);
    EXPECT_EQ(p.landing_posture_from_plan, k != TaskClass::kFlip && k != TaskClass::kJumpUnderBar &&
                                               k != TaskClass::kJump) << taskClassName(k);
    EXPECT_EQ(p.flight_clock_from_measured_fall, k == TaskClass::kJumpOverObstacle) << taskClassName(k);
    EXPECT_EQ(p.untuck_from_plan, k == TaskClass::kJumpOverObstacle) << taskClassName(k);
  }
}

TEST(ControllerConfig, TaskProfilesNeedEveryClassAndEveryFieldAndNothingElse) {
  const auto load = [](const std::string& p) { loadControllerConfig(p); };
  const std::string shipped = defaultControllerConfigPath();
  const std::string plain_jump =
      "  jump:\n    use_plan_flight: true\n    attitude_lead_time: 0.0\n    trailing_feet_raise: 0.0\n"
      "    trailing_feet_level_gain: 0.0\n    landing_posture_from_plan: false\n"
      "    flight_clock_from_measured_fall: false\n    untuck_from_plan: false\n";
  std::string m = test::refusalAfterEdit(shipped, plain_jump, "", load);
  EXPECT_NE(m.find("missing section 'task_profiles.jump'"), std::string::npos) << m;
  m = test::refusalAfterEdit(shipped, "  jump_under_bar:", "  jump_below_bar:", load);
  EXPECT_NE(m.find("missing section 'task_profiles.jump_under_bar'"), std::string::npos) << m;
  EXPECT_NE(m.find("unknown key task_profiles.jump_below_bar"), std::string::npos) << m;
  m = test::refusalAfterEdit(shipped, "    untuck_from_plan: true",
                             "    untuck_from_plan: true\n    untuck_early: true", load);
  EXPECT_NE(m.find("unknown key task_profiles.jump_over_obstacle.untuck_early"), std::string::npos) << m;
  m = test::refusalAfterEdit(shipped, "    trailing_feet_level_gain: 0.5", "    trailing_feet_level_gian: 0.5", load);
  EXPECT_NE(m.find("missing field 'task_profiles.flip_onto_desk.trailing_feet_level_gain'"), std::string::npos) << m;
  EXPECT_NE(m.find("unknown key task_profiles.flip_onto_desk.trailing_feet_level_gian"), std::string::npos) << m;
  m = test::refusalAfterEdit(shipped, "    attitude_lead_time: 0.03", "    attitude_lead_time: 0.5", load);
  EXPECT_NE(m.find("task_profiles.flip_onto_desk.attitude_lead_time = 0.5 outside"), std::string::npos) << m;
}

TEST(ControllerConfig, UntuckFromPlanWithoutThePlansFlightIsRefused) {
  ControllerConfig c = loadControllerConfig(defaultControllerConfigPath());
  c.profile(TaskClass::kJumpOverObstacle).use_plan_flight = false;
  const std::string v = validateControllerConfig(c);
  EXPECT_NE(v.find("task_profiles.jump_over_obstacle: untuck_from_plan needs use_plan_flight"), std::string::npos) << v;
}

}  // namespace
}  // namespace jump::fsm
