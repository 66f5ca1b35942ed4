// The whole library load as jump_ctrl does it: the input is index.yaml of a library directory that holds the
// stored planner output of tests/sim/data (symbolic links), loaded with TrajectoryLibrary::load(dir, model)
// (index, trajectory files, checksums, plausibility), then the selector asked for every entry's task, nearby
// tasks and the input's own numbers.
#include <unistd.h>

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>

#include "jump/robot_model.h"
#include "jump/trajectory_library.h"

namespace fs = std::filesystem;

namespace {
std::string makeLibraryDir() {
  char tmpl[] = "/tmp/jump_fuzz_library_XXXXXX";
  if (!::mkdtemp(tmpl)) std::abort();
  const fs::path dir(tmpl);
  for (const auto& e : fs::directory_iterator(fs::path(JUMP_SOURCE_DIR) / "tests/sim/data"))
    if (e.path().extension() == ".traj") fs::create_symlink(e.path(), dir / e.path().filename());
  return dir.string();
}
struct LibraryDir {
  std::string path = makeLibraryDir();
  ~LibraryDir() {
    std::error_code ec;
    fs::remove_all(path, ec);
  }
};
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static const jump::RobotModel model = jump::loadRobotModel(jump::defaultRobotConfigPath());
  static LibraryDir dir;
  {
    std::ofstream out(dir.path + "/index.yaml", std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  }
  jump::TrajectoryLibrary lib;
  try {
    jump::IndexLoadReport report;
    lib = jump::TrajectoryLibrary::load(dir.path, model, &report);
  } catch (const std::exception&) {
    return 0;
  }
  // The input's last bytes as a task offset: the selector must answer any task.
  double offset = 0;
  if (size >= sizeof(double)) std::memcpy(&offset, data + size - sizeof(double), sizeof(double));
  for (const jump::LibraryEntry& e : lib.entries()) {
    for (int variant = 0; variant < 4; ++variant) {
      jump::JumpTask task = e.task;
      if (variant == 1) task.distance += 0.05;
      if (variant == 2) task.rotation -= 0.2;
      if (variant == 3) task.distance += offset;
      jump::SelectorOptions opt;
      opt.require_certified = variant % 2 == 1;
      const jump::Selection s = lib.select(task, opt);
      if (s.ok && (s.entry == nullptr || s.trajectory == nullptr || s.trajectory->frames.empty())) std::abort();
    }
  }
  return 0;
}
