// jump::configDir(): the API over the environment over the build's source config/ (the installed-package
// and beside-the-executable steps are exercised by tests/package/check_package.sh).
#include <gtest/gtest.h>

#include <cstdlib>
#include <string>

#include "jump/config_dir.h"
#include "jump/robot_model.h"

namespace {

struct EnvGuard {
  EnvGuard() {
    const char* v = std::getenv("JUMP_CONFIG_DIR");
    had = v != nullptr;
    if (had) old = v;
  }
  ~EnvGuard() {
    if (had) setenv("JUMP_CONFIG_DIR", old.c_str(), 1);
    else unsetenv("JUMP_CONFIG_DIR");
    jump::setConfigDir("");
  }
  bool had = false;
  std::string old;
};

TEST(ConfigDir, InTreeDefaultIsTheSourceConfigFolder) {
  EnvGuard g;
  unsetenv("JUMP_CONFIG_DIR");
  const std::string dir = jump::configDir();
  EXPECT_EQ(dir.substr(dir.size() - 7), "/config") << dir;
  EXPECT_NO_THROW(jump::loadRobotModel(jump::defaultRobotConfigPath()));
  EXPECT_EQ(jump::configPath("robot/mini_cheetah.yaml"), jump::defaultRobotConfigPath());
}

TEST(ConfigDir, EnvironmentThenApiOverride) {
  EnvGuard g;
  const std::string in_tree = (unsetenv("JUMP_CONFIG_DIR"), jump::configDir());
  setenv("JUMP_CONFIG_DIR", "/tmp/jump-env-config", 1);
  EXPECT_EQ(jump::configDir(), "/tmp/jump-env-config");
  EXPECT_EQ(jump::defaultRobotConfigPath(), "/tmp/jump-env-config/robot/mini_cheetah.yaml");
  setenv("JUMP_CONFIG_DIR", "", 1);  // empty: ignored
  EXPECT_EQ(jump::configDir(), in_tree);
  setenv("JUMP_CONFIG_DIR", "/tmp/jump-env-config", 1);
  jump::setConfigDir("/tmp/jump-api-config");
  EXPECT_EQ(jump::configDir(), "/tmp/jump-api-config");
  jump::setConfigDir("");
  EXPECT_EQ(jump::configDir(), "/tmp/jump-env-config");
}

}  // namespace
