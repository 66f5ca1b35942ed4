#pragma once
// Where the shipped configuration (config/robot, config/controller, ...) is read from at run time.
//
// configDir() resolves, first match wins:
//   1. setConfigDir(dir) (API; an empty string clears it);
//   2. the environment variable JUMP_CONFIG_DIR, when set and not empty;
//   3. the installed package's share directory, registered by code compiled against the installed package
//      (its CMake config defines JUMP_PACKAGE_CONFIG_DIR on jump::common; see the end of this header);
//   4. <directory of the running executable>/../share/quadruped_jump/config, when it is a directory
//      (installed binaries: relocatable with their prefix);
//   5. the config/ folder of the source tree the library was built from (in-tree builds and tests).
// No step fails: the result is always a path; loading a file from it reports a missing file.
#include <string>

namespace jump {

std::string configDir();
// configDir() + "/" + relative.
std::string configPath(const std::string& relative);
// API override of the configuration directory (step 1); "" goes back to the other steps.
void setConfigDir(const std::string& dir);

namespace detail {
// Step 3. Returns true (for the static initialiser below).
bool registerPackageConfigDir(const char* dir);
}  // namespace detail

}  // namespace jump

#ifdef JUMP_PACKAGE_CONFIG_DIR
// Compiled into a project built against the installed package: makes that package's share directory the
// default for every library call (defaultRobotConfigPath(), defaultControllerConfigPath(), ...).
namespace jump::detail {
inline const bool kPackageConfigDirRegistered = registerPackageConfigDir(JUMP_PACKAGE_CONFIG_DIR);
}  // namespace jump::detail
#endif
