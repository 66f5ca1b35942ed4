// The command-line helpers every program uses (common/cli/, README "Command line"): strict numbers, the parse
// wrapper's exit codes (CLI11's own codes never leak), renamed options, the shared task flags, JSON text, and
// the exact name tables of the controller.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "jump/version.h"
#include "jump_cli/cli.h"
#include "jump_cli/json.h"
#include "jump_cli/task_flags.h"
#include "jump_fsm/jump_controller_enums.h"

namespace jump::cli {
namespace {

TEST(StrictNumbers, RealsAreDecimalFiniteAndWhole) {
  for (const char* ok : {"0", "1", "-0.5", "+2", "1e-3", "1E3", ".5", "5.", "-6.283185307179586", "1e-400"})
    EXPECT_EQ(checkReal(ok), "") << ok;
  for (const char* bad : {"", " 1", "1 ", "abc", "1.5x", "0.3m", "1..2", "e3", "1e", "0x10", "1,5", "--1", "."})
    EXPECT_NE(checkReal(bad), "") << bad;
  for (const char* non_finite : {"nan", "NaN", "-nan", "inf", "-Inf", "infinity", "1e999", "-1e999"})
    EXPECT_NE(checkReal(non_finite), "") << non_finite;
  EXPECT_NE(checkReal("nan").find("finite"), std::string::npos);
  EXPECT_NE(checkReal("1e999").find("range"), std::string::npos);
  EXPECT_DOUBLE_EQ(parseReal("0.25", "--x"), 0.25);
  EXPECT_THROW(parseReal("abc", "--x"), UsageError);
}

TEST(StrictNumbers, IntegersHaveNoFractionAndCountsNoSign) {
  for (const char* ok : {"0", "12", "-3", "+4"}) EXPECT_EQ(checkInteger(ok), "") << ok;
  for (const char* bad : {"", "1.5", "1e3", "abc", "12x", " 1", "0x10", "-"}) EXPECT_NE(checkInteger(bad), "") << bad;
  EXPECT_EQ(checkUnsigned("7"), "");
  EXPECT_NE(checkUnsigned("-1").find("negative"), std::string::npos);
  EXPECT_NE(checkUnsigned("1.0"), "");
}

// Parses `args` with an app holding one option of each kind; returns parse()'s code.
struct Parsed {
  double real = 0;
  int integer = 0;
  uint64_t count = 0;
  std::vector<double> list;
  std::optional<double> maybe;
  int rc = -1;
};
Parsed parseArgs(std::vector<std::string> args) {
  Parsed p;
  CLI::App app{"test", "test_cli"};
  app.add_option("--real", p.real);
  app.add_option("--int", p.integer);
  app.add_option("--count", p.count);
  app.add_option("--list", p.list)->delimiter(',');
  app.add_option("--maybe", p.maybe);
  addRenamedOption(app, "--old", "--real");
  p.rc = parse(app, std::move(args));
  return p;
}

TEST(Parse, HelpAndVersionExitZeroAndEveryErrorExitsTwo) {
  EXPECT_EQ(parseArgs({"--help"}).rc, kExitOk);
  EXPECT_EQ(parseArgs({"--version"}).rc, kExitOk);
  EXPECT_EQ(parseArgs({"--bogus"}).rc, kExitUsage);        // CLI11: 109
  EXPECT_EQ(parseArgs({"--real"}).rc, kExitUsage);         // missing value
  EXPECT_EQ(parseArgs({"--real", "abc"}).rc, kExitUsage);  // CLI11: 105 / 104
  EXPECT_EQ(parseArgs({"--real", "nan"}).rc, kExitUsage);  // CLI11 alone takes it
  EXPECT_EQ(parseArgs({"--real", "inf"}).rc, kExitUsage);
  EXPECT_EQ(parseArgs({"--real", ""}).rc, kExitUsage);     // CLI11 alone makes it 0
  EXPECT_EQ(parseArgs({"--real", "0x10"}).rc, kExitUsage);
  EXPECT_EQ(parseArgs({"--int", "1.5"}).rc, kExitUsage);
  EXPECT_EQ(parseArgs({"--int", "99999999999"}).rc, kExitUsage);
  EXPECT_EQ(parseArgs({"--count", "-1"}).rc, kExitUsage);  // CLI11 alone wraps it to 2^64 - 1
  EXPECT_EQ(parseArgs({"--list", "0.3,abc"}).rc, kExitUsage);
  EXPECT_EQ(parseArgs({"--maybe", "nan"}).rc, kExitUsage);
  EXPECT_EQ(parseArgs({"--old", "1"}).rc, kExitUsage);
  EXPECT_EQ(parseArgs({"--old"}).rc, kExitUsage);
  EXPECT_EQ(parseArgs({"extra"}).rc, kExitUsage);
}

TEST(Parse, GoodValuesGoThrough) {
  const Parsed p = parseArgs({"--real", "-0.25", "--int", "-3", "--count", "18446744073709551615", "--list",
                              "0.3,0.5", "--maybe", "1e-2"});
  EXPECT_EQ(p.rc, -1);
  EXPECT_DOUBLE_EQ(p.real, -0.25);
  EXPECT_EQ(p.integer, -3);
  EXPECT_EQ(p.count, std::numeric_limits<uint64_t>::max());
  EXPECT_EQ(p.list, (std::vector<double>{0.3, 0.5}));
  ASSERT_TRUE(p.maybe);
  EXPECT_DOUBLE_EQ(*p.maybe, 0.01);
}

TEST(Parse, VersionIsTheProjectVersion) {
  EXPECT_EQ(versionText("sim_jump"), std::string("sim_jump ") + JUMP_VERSION + " (quadruped_jumping)");
  EXPECT_STRNE(JUMP_VERSION, "");
}

TEST(Parse, OneOfMatchesExactly) {
  std::string mode;
  CLI::App app{"test", "test_cli"};
  app.add_option("MODE", mode)->check(oneOf({"stand_up", "passive"}, "mode"));
  EXPECT_EQ(parse(app, {"stand-up"}), kExitUsage);
  EXPECT_EQ(parse(app, {"STAND_UP"}), kExitUsage);
  EXPECT_EQ(parse(app, {"1"}), kExitUsage);
  EXPECT_EQ(parse(app, {"stand_up"}), -1);
  EXPECT_EQ(mode, "stand_up");
}

// The task flags through a parser, as the programs use them.
JumpTask taskOf(std::vector<std::string> args, int* rc = nullptr) {
  TaskFlags flags;
  CLI::App app{"test", "test_cli"};
  addTaskFlags(app, &flags);
  const int code = parse(app, std::move(args));
  if (rc) *rc = code;
  if (code >= 0) throw UsageError("parse error");
  return taskFromFlags(flags);
}

TEST(TaskFlags, PresetsAndFlagsBuildValidTasks) {
  const JumpTask window = taskOf({"--preset", "window_30cm"});
  EXPECT_EQ(window.family, JumpFamily::kFrontJump);
  EXPECT_EQ(window.num_obstacles, 2);
  const JumpTask flip = taskOf({"--family", "left_flip", "--distance", "0.4", "--ground-obstacle", "0.1,0.2,0.27"});
  EXPECT_DOUBLE_EQ(flip.rotation, -2 * M_PI);
  EXPECT_DOUBLE_EQ(flip.distance, 0.4);
  ASSERT_EQ(flip.num_obstacles, 1);
  EXPECT_EQ(flip.obstacles[0].kind, Obstacle::Kind::kGround);
  EXPECT_DOUBLE_EQ(flip.obstacles[0].height, 0.27);
  // Negative numbers are values, not flags.
  const JumpTask rear = taskOf({"--family", "rear_jump", "--distance", "-0.3", "--aerial-obstacle", "-0.2,-0.1,0.5"});
  EXPECT_DOUBLE_EQ(rear.distance, -0.3);
  EXPECT_EQ(rear.obstacles[0].kind, Obstacle::Kind::kAerial);
  EXPECT_DOUBLE_EQ(rear.obstacles[0].start, -0.2);
  const JumpTask desk = taskOf({"--family", "front_jump", "--landing-height", "0.27", "--landing-surface-start", "0.3"});
  EXPECT_DOUBLE_EQ(desk.landing_surface_start, 0.3);
  const JumpTask defaults = taskOf({"--family", "yaw_spin"});
  EXPECT_DOUBLE_EQ(defaults.rotation, M_PI);
}

TEST(TaskFlags, BadFlagsAreUsageErrorsWithTheReason) {
  auto why = [](std::vector<std::string> args) {
    try {
      taskOf(std::move(args));
    } catch (const UsageError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_NE(why({}).find("no task"), std::string::npos);
  EXPECT_NE(why({"--family", "front_jump", "--ground-obstacle", "0.1,0.2"}).find("START,END,HEIGHT"), std::string::npos);
  EXPECT_NE(why({"--family", "front_jump", "--ground-obstacle", "0.1,abc,0.2"}).find("not a number"), std::string::npos);
  EXPECT_NE(why({"--family", "front_jump", "--ground-obstacle", "0.1,0.2,nan"}).find("finite"), std::string::npos);
  EXPECT_NE(why({"--family", "front_jump", "--ground-obstacle", "0.1,0.2,0.1,"}).find("START,END,HEIGHT"), std::string::npos);
  EXPECT_NE(why({"--preset", "back_flip", "--distance", "0.1"}).find("--preset"), std::string::npos);
  EXPECT_NE(why({"--family", "front_jump", "--landing-surface-start", "0.3"}).find("--landing-height"), std::string::npos);
  EXPECT_NE(why({"--family", "back_flip", "--rotation", "1.0"}).find("negative pitch"), std::string::npos);
  EXPECT_NE(why({"--family", "front_jump", "--distance", "-0.4"}).find("positive distance"), std::string::npos);
  int rc = 0;
  EXPECT_THROW(taskOf({"--family", "sideways"}, &rc), UsageError);
  EXPECT_EQ(rc, kExitUsage);
  EXPECT_THROW(taskOf({"--family", "front_jump", "--distance", "x"}, &rc), UsageError);
  EXPECT_EQ(rc, kExitUsage);
  EXPECT_THROW(taskOf({"--family", "front_jump", "--obstacle", "ground:0.1:0.2:0.1"}, &rc), UsageError);
  EXPECT_EQ(rc, kExitUsage);  // renamed
  EXPECT_THROW(taskOf({"--family", "front_jump", "--landing-start", "0.3"}, &rc), UsageError);
  EXPECT_EQ(rc, kExitUsage);
  TaskFlags direct;
  direct.family = "moon_jump";  // past the parser's check
  EXPECT_THROW(taskFromFlags(direct), UsageError);
}

TEST(Json, NonFiniteNumbersAreNullAndStringsAreEscaped) {
  Json j;
  j["nan"] = std::numeric_limits<double>::quiet_NaN();
  j["inf"] = -std::numeric_limits<double>::infinity();
  j["id"] = std::string("q\"uote\\back\nline\x01") + "\xff\xfe";  // control characters and invalid UTF-8
  j["design"] = std::vector<double>{1.5, std::nan("")};
  j["v"] = jsonVec3(Vec3(1, std::nan(""), 3));
  const std::string text = dumpJson(j);
  EXPECT_EQ(text.find("nan"), text.find("\"nan\"") + 1);  // only the key
  EXPECT_EQ(text.find("inf\":"), text.find("\"inf\":") + 1);
  const Json back = Json::parse(text);
  EXPECT_TRUE(back["nan"].is_null());
  EXPECT_TRUE(back["inf"].is_null());
  EXPECT_TRUE(back["design"][1].is_null());
  EXPECT_TRUE(back["v"][1].is_null());
  EXPECT_EQ(back["id"].get<std::string>().substr(0, 17), "q\"uote\\back\nline\x01");
  EXPECT_EQ(text.find('\n'), std::string::npos);  // one line
}

TEST(NameTables, ModesAndStatesMatchExactlyNeverANumber) {
  using namespace jump::fsm;
  EXPECT_EQ(controlModeFromName("stand_up"), ControlMode::kStandUp);
  EXPECT_EQ(controlModeFromName("damping"), ControlMode::kDamping);
  for (const char* bad : {"stand-up", "Stand_Up", "standup", "1", "0", "99", "", " passive"})
    EXPECT_FALSE(controlModeFromName(bad).has_value()) << bad;
  for (const std::string& n : controlModeNames()) EXPECT_EQ(controlModeName(*controlModeFromName(n)), n);
  EXPECT_EQ(fsmStateFromName("BALANCE_STAND"), FsmStateName::kBalanceStand);
  EXPECT_FALSE(fsmStateFromName("balance_stand").has_value());
  for (const std::string& n : fsmStateNames()) EXPECT_EQ(fsmStateName(*fsmStateFromName(n)), n);
}

}  // namespace
}  // namespace jump::cli
