// The library builder with the real planner (planJump) on a tiny spec and tiny budgets: the binary's
// build, a real SIGKILL mid-build and the resume give the same index as an uninterrupted run with another
// thread count; the result loads and selects. Budgets are tiny, so most tasks are recorded infeasible:
// what is tested is the pipeline, not plan quality.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "jump/trajectory_library.h"
#include "library_fixtures.h"

namespace jump::planner {
namespace {
namespace fs = std::filesystem;

const char* kSpec = R"(format: jump_library_spec
version: 1
name: planner_tiny
solver: lshade
budget: 600
seed: 3
groups:
  - {name: spin, family: yaw_spin, count: 2, rotation: [1.571, 3.142]}
  - {name: front, family: front_jump, count: 2, distance: [0.3, 0.5]}
)";

std::string writeSpec(const std::string& dir) {
  const std::string path = dir + "/spec.yaml";
  std::ofstream(path) << kSpec;
  return path;
}

// Runs `jump_planner library` as a child; returns its pid (not waited for).
pid_t startBuild(const std::string& spec, const std::string& out, const char* threads) {
  const pid_t pid = ::fork();
  if (pid == 0) {
    ::execl(JUMP_PLANNER_BIN, JUMP_PLANNER_BIN, "library", "--spec", spec.c_str(), "--out", out.c_str(), "--threads",
            threads, "--quiet", static_cast<char*>(nullptr));
    ::_exit(127);
  }
  return pid;
}

int waitExit(pid_t pid) {
  int status = 0;
  ::waitpid(pid, &status, 0);
  return WIFEXITED(status) ? WEXITSTATUS(status) : -WTERMSIG(status);
}

long countRecords(const std::string& dir) {
  long n = 0;
  if (fs::is_directory(dir + "/tasks"))
    for (const auto& f : fs::directory_iterator(dir + "/tasks")) n += f.path().extension() == ".yaml";
  return n;
}

TEST(LibraryWithPlanner, KilledBuildResumesToTheUninterruptedIndex) {
  const std::string base = testing_lib::freshDir("planner");
  const std::string spec = writeSpec(base);
  const std::string ref = base + "/ref", dir = base + "/killed";
  ASSERT_EQ(waitExit(startBuild(spec, ref, "2")), 0);
  // Kill the second build once its first task is recorded (bounded wait: 60 s).
  const pid_t pid = startBuild(spec, dir, "1");
  for (int i = 0; i < 60000 && countRecords(dir) < 1; ++i) ::usleep(1000);
  ::kill(pid, SIGKILL);
  const int killed = waitExit(pid);
  const long done_at_kill = countRecords(dir);
  EXPECT_GE(done_at_kill, 1);
  if (killed != -SIGKILL) GTEST_SKIP() << "the build finished before the kill (" << killed << ")";
  EXPECT_LT(done_at_kill, 4);
  ASSERT_EQ(waitExit(startBuild(spec, dir, "2")), 0);
  EXPECT_EQ(testing_lib::canonicalIndex(dir), testing_lib::canonicalIndex(ref));
  // Whatever was feasible loads, verifies and is selectable by its own task.
  IndexLoadReport report;
  const TrajectoryLibrary lib = TrajectoryLibrary::load(dir, &report);
  EXPECT_TRUE(report.errors.empty()) << ::testing::PrintToString(report.errors);
  for (const LibraryEntry& e : lib.entries()) {
    const Selection s = lib.select(e.task, SelectorOptions{});
    ASSERT_TRUE(s.ok) << e.id << ": " << s.reason;
    EXPECT_EQ(s.distance, 0.0);
    EXPECT_GT(s.trajectory->frames.size(), 10u);
  }
}

TEST(LibraryWithPlanner, InfeasibleTasksAreRecordedWithTheirViolatedGroups) {
  const std::string base = testing_lib::freshDir("planner_infeasible");
  const std::string spec = writeSpec(base);
  const std::string dir = base + "/lib";
  // Ten evaluations per task: nothing can be feasible.
  const pid_t pid = ::fork();
  if (pid == 0) {
    ::execl(JUMP_PLANNER_BIN, JUMP_PLANNER_BIN, "library", "--spec", spec.c_str(), "--out", dir.c_str(),
            "--budget-scale", "0.0167", "--threads", "1", "--quiet", static_cast<char*>(nullptr));
    ::_exit(127);
  }
  ASSERT_EQ(waitExit(pid), 0);
  IndexLoadReport report;
  const LibraryIndex idx = readLibraryIndex(dir + "/index.yaml", &report, dir);
  EXPECT_TRUE(report.errors.empty());
  ASSERT_EQ(idx.entries.size(), 4u);
  for (const auto& e : idx.entries) {
    EXPECT_FALSE(e.feasible) << e.id;
    EXPECT_FALSE(e.violated.empty()) << e.id;
    EXPECT_EQ(e.evaluations, 10) << e.id;
  }
}

}  // namespace
}  // namespace jump::planner
