#include "jump/config_dir.h"

#include <sys/stat.h>
#include <unistd.h>

#include <climits>
#include <cstdlib>
#include <mutex>

#ifndef JUMP_SOURCE_CONFIG_DIR
#error "JUMP_SOURCE_CONFIG_DIR must be defined by the build (common/CMakeLists.txt)"
#endif

namespace jump {
namespace {

struct Dirs {
  std::mutex mutex;
  std::string api;      // step 1
  std::string package;  // step 3
};

Dirs& dirs() {
  static Dirs d;  // function-local: safe from other translation units' static initialisers
  return d;
}

bool isDirectory(const std::string& path) {
  struct stat st;
  return !path.empty() && ::stat(path.c_str(), &st) == 0 && S_ISDIR(st.st_mode);
}

// Step 4: <exe dir>/../share/quadruped_jump/config.
std::string besideExecutable() {
  char buf[PATH_MAX];
  const ssize_t n = ::readlink("/proc/self/exe", buf, sizeof(buf) - 1);
  if (n <= 0) return {};
  std::string exe(buf, static_cast<size_t>(n));
  const size_t slash = exe.find_last_of('/');
  if (slash == std::string::npos) return {};
  const std::string dir = exe.substr(0, slash) + "/../share/quadruped_jump/config";
  return isDirectory(dir) ? dir : std::string();
}

}  // namespace

std::string configDir() {
  {
    Dirs& d = dirs();
    std::lock_guard<std::mutex> lock(d.mutex);
    if (!d.api.empty()) return d.api;
    const char* env = std::getenv("JUMP_CONFIG_DIR");
    if (env != nullptr && *env != '\0') return env;
    if (!d.package.empty()) return d.package;
  }
  const std::string installed = besideExecutable();
  if (!installed.empty()) return installed;
  return JUMP_SOURCE_CONFIG_DIR;
}

std::string configPath(const std::string& relative) { return configDir() + "/" + relative; }

void setConfigDir(const std::string& dir) {
  Dirs& d = dirs();
  std::lock_guard<std::mutex> lock(d.mutex);
  d.api = dir;
}

namespace detail {
bool registerPackageConfigDir(const char* dir) {
  Dirs& d = dirs();
  std::lock_guard<std::mutex> lock(d.mutex);
  d.package = dir != nullptr ? dir : "";
  return true;
}
}  // namespace detail

}  // namespace jump
