// Library build with a deterministic fake planner: resume after a stop or a real SIGKILL gives the same index
// as an uninterrupted build; shards merged equal a single run; thread count does not matter; stale and
// corrupt records are replanned; infeasible tasks are recorded.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>

#include <filesystem>
#include <fstream>

#include "jump/trajectory_library.h"
#include "library_fixtures.h"

namespace jump::planner {
namespace {
namespace fs = std::filesystem;
using testing_lib::canonicalIndex;
using testing_lib::fakePlanner;
using testing_lib::freshDir;

LibrarySpec tinySpec(long count = 12) {
  return parseLibrarySpec(R"(
format: jump_library_spec
version: 1
name: tiny
budget: 50
seed: 7
groups:
  - {name: fj, family: front_jump, count: )" + std::to_string(count) + R"(, distance: [0.2, 0.8]}
  - {name: bf, family: back_flip, count: 4, distance: [-0.2, 0.1], budget_factor: 2}
  - name: over
    family: front_jump
    count: 4
    distance: [0.7, 1.0]
    ground_obstacle: {height: [0.05, 0.35], center_fraction: 0.42, width: 0.06}
tasks:
  - {id: showcase_back_flip, family: back_flip, rotation: -6.283185307179586}
)");
}

BuildOptions quiet(const std::string& dir, int threads = 1) {
  BuildOptions o;
  o.out_dir = dir;
  o.threads = threads;
  o.progress = nullptr;
  return o;
}

long countRecords(const std::string& dir) {
  long n = 0;
  if (!fs::is_directory(dir + "/tasks")) return 0;
  for (const auto& f : fs::directory_iterator(dir + "/tasks"))
    if (f.path().extension() == ".yaml") ++n;
  return n;
}

TEST(LibraryBuild, BuildsEveryTaskSortedByEnergyWithInfeasibleRecorded) {
  const LibrarySpec spec = tinySpec();
  const std::string dir = freshDir("build_all");
  const BuildReport r = buildLibrary(spec, quiet(dir, 2), fakePlanner());
  EXPECT_EQ(r.shard_tasks, static_cast<long>(spec.tasks.size()));
  EXPECT_EQ(r.planned, r.shard_tasks);
  EXPECT_TRUE(r.errors.empty());
  EXPECT_GT(r.infeasible, 0);  // the fake planner fails every 5th seed
  IndexLoadReport report;
  const LibraryIndex idx = readLibraryIndex(dir + "/index.yaml", &report, dir);
  EXPECT_TRUE(report.errors.empty()) << ::testing::PrintToString(report.errors);
  ASSERT_EQ(idx.entries.size(), spec.tasks.size());
  EXPECT_EQ(idx.robot, "mini_cheetah");
  bool seen_infeasible = false;
  for (size_t i = 0; i < idx.entries.size(); ++i) {
    const LibraryEntry& e = idx.entries[i];
    if (!e.feasible) {
      seen_infeasible = true;
      EXPECT_FALSE(e.violated.empty());
      EXPECT_EQ(e.file, "tasks/" + e.id + ".yaml");
      continue;
    }
    EXPECT_FALSE(seen_infeasible) << "feasible entry after an infeasible one";
    if (i > 0 && idx.entries[i - 1].feasible) {
      EXPECT_LE(idx.entries[i - 1].optimal_energy_cost, e.optimal_energy_cost);
    }
    EXPECT_NO_THROW(readTrajectory(dir + "/" + e.file));
  }
  // The library loads and selects.
  IndexLoadReport lr;
  const TrajectoryLibrary lib = TrajectoryLibrary::load(dir, &lr);
  EXPECT_TRUE(lr.errors.empty());
  EXPECT_EQ(static_cast<long>(lib.size()), r.feasible);
}

TEST(LibraryBuild, ResultsDoNotDependOnThreads) {
  const LibrarySpec spec = tinySpec();
  const std::string a = freshDir("threads1"), b = freshDir("threads3");
  buildLibrary(spec, quiet(a, 1), fakePlanner(1));
  buildLibrary(spec, quiet(b, 3), fakePlanner(1));
  EXPECT_EQ(canonicalIndex(a), canonicalIndex(b));
}

TEST(LibraryBuild, RerunSkipsFinishedTasks) {
  const LibrarySpec spec = tinySpec();
  const std::string dir = freshDir("rerun");
  buildLibrary(spec, quiet(dir), fakePlanner());
  const std::string before = canonicalIndex(dir);
  long calls = 0;
  const BuildReport r = buildLibrary(spec, quiet(dir), [&calls](const LibraryTaskSpec& t, long b, int th) {
    ++calls;
    return fakePlanner()(t, b, th);
  });
  EXPECT_EQ(calls, 0);
  EXPECT_EQ(r.resumed, static_cast<long>(spec.tasks.size()));
  EXPECT_EQ(canonicalIndex(dir), before);
}

TEST(LibraryBuild, ResumeAfterStopEqualsUninterrupted) {
  const LibrarySpec spec = tinySpec();
  const std::string ref = freshDir("stop_ref"), dir = freshDir("stop");
  buildLibrary(spec, quiet(ref), fakePlanner());
  const BuildReport first = buildLibrary(spec, [&] { auto o = quiet(dir); o.stop_after = 5; return o; }(), fakePlanner());
  EXPECT_TRUE(first.stopped_early);
  EXPECT_EQ(first.planned, 5);
  // The partial index names only the finished tasks; index.yaml (= complete) is not there yet.
  IndexLoadReport partial_report;
  EXPECT_EQ(readLibraryIndex(dir + "/index.partial.yaml", &partial_report, dir).entries.size(), 5u);
  EXPECT_FALSE(fs::exists(dir + "/index.yaml"));
  const BuildReport second = buildLibrary(spec, quiet(dir, 2), fakePlanner());
  EXPECT_EQ(second.resumed, 5);
  EXPECT_EQ(second.planned, static_cast<long>(spec.tasks.size()) - 5);
  EXPECT_EQ(canonicalIndex(dir), canonicalIndex(ref));
  // Each run logged its measured cost: a header and one line per run, tasks planned 5 then the rest.
  std::ifstream log(dir + "/" + kBuildLogName);
  std::vector<std::string> lines;
  for (std::string l; std::getline(log, l);) lines.push_back(l);
  ASSERT_EQ(lines.size(), 3u);
  EXPECT_EQ(lines[0].rfind("started_utc,shard,planned,", 0), 0u);
  EXPECT_NE(lines[1].find(",1/1,5,"), std::string::npos) << lines[1];
  EXPECT_NE(lines[2].find(",1/1," + std::to_string(spec.tasks.size() - 5) + ","), std::string::npos) << lines[2];
  EXPECT_GE(second.cpu_seconds, 0.0);
}

TEST(LibraryBuild, ResumeAfterSigkillEqualsUninterrupted) {
  const LibrarySpec spec = tinySpec(40);
  const std::string ref = freshDir("kill_ref"), dir = freshDir("kill");
  buildLibrary(spec, quiet(ref, 2), fakePlanner());
  const pid_t child = ::fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    // 20 ms per task on two threads: about 0.5 s for the whole spec, long enough to be killed midway.
    buildLibrary(spec, quiet(dir, 2), fakePlanner(20));
    ::_exit(0);
  }
  // Kill it once a few tasks are on disk (bounded wait).
  for (int i = 0; i < 2000 && countRecords(dir) < 6; ++i) ::usleep(1000);
  ::kill(child, SIGKILL);
  int status = 0;
  ::waitpid(child, &status, 0);
  ASSERT_TRUE(WIFSIGNALED(status)) << "the build finished before it could be killed";
  const long on_disk = countRecords(dir);
  EXPECT_GE(on_disk, 6);
  EXPECT_LT(on_disk, static_cast<long>(spec.tasks.size()));
  // The index left behind only names complete entries.
  {
    IndexLoadReport rep;
    EXPECT_FALSE(fs::exists(dir + "/index.yaml"));
    const LibraryIndex partial = readLibraryIndex(dir + "/index.partial.yaml", &rep, dir);
    EXPECT_TRUE(rep.errors.empty()) << ::testing::PrintToString(rep.errors);
    for (const auto& e : partial.entries) {
      if (e.feasible) {
        EXPECT_NO_THROW(readTrajectory(dir + "/" + e.file));
      }
    }
  }
  // A temporary file of a dead writer is tidied away (pid 999999999 does not exist).
  std::ofstream(dir + "/fj_000.traj.tmp.999999999") << "half";
  const BuildReport resumed = buildLibrary(spec, quiet(dir, 1), fakePlanner());
  EXPECT_FALSE(fs::exists(dir + "/fj_000.traj.tmp.999999999"));
  EXPECT_GE(resumed.resumed, on_disk - 1);  // a record may be mid-write at the kill: never half-indexed
  EXPECT_EQ(resumed.resumed + resumed.planned, static_cast<long>(spec.tasks.size()));
  EXPECT_EQ(canonicalIndex(dir), canonicalIndex(ref));
  EXPECT_FALSE(fs::exists(dir + "/index.partial.yaml"));
}

TEST(LibraryBuild, ThreeShardsMergedEqualASingleRun) {
  const LibrarySpec spec = tinySpec();
  const std::string single = freshDir("single"), merged = freshDir("merged");
  buildLibrary(spec, quiet(single), fakePlanner());
  std::vector<std::string> shards;
  long total = 0;
  for (int k = 0; k < 3; ++k) {
    shards.push_back(freshDir("shard" + std::to_string(k)));
    BuildOptions o = quiet(shards.back());
    o.shard_index = k;
    o.shard_count = 3;
    total += buildLibrary(spec, o, fakePlanner()).shard_tasks;
  }
  EXPECT_EQ(total, static_cast<long>(spec.tasks.size()));
  std::vector<std::string> errors;
  const LibraryIndex idx = mergeLibraries(shards, merged, &errors);
  EXPECT_TRUE(errors.empty()) << ::testing::PrintToString(errors);
  EXPECT_EQ(idx.entries.size(), spec.tasks.size());
  EXPECT_EQ(canonicalIndex(merged), canonicalIndex(single));
  // Merging a shard twice is harmless; a conflicting duplicate is reported.
  errors.clear();
  mergeLibraries({shards[0], shards[0], shards[1], shards[2]}, merged, &errors);
  EXPECT_TRUE(errors.empty());
  const std::string rogue = freshDir("rogue");
  LibrarySpec other = spec;
  for (auto& t : other.tasks) t.seed += 1;  // same ids, different runs
  BuildOptions o = quiet(rogue);
  o.shard_index = 0;
  o.shard_count = 3;
  buildLibrary(other, o, fakePlanner());
  errors.clear();
  mergeLibraries({shards[0], shards[1], shards[2], rogue}, freshDir("merged2"), &errors);
  EXPECT_FALSE(errors.empty());
  for (const auto& e : errors) EXPECT_NE(e.find("conflicts"), std::string::npos) << e;
}

TEST(LibraryBuild, CorruptOrStaleRecordsAreReplanned) {
  const LibrarySpec spec = tinySpec();
  const std::string dir = freshDir("corrupt");
  buildLibrary(spec, quiet(dir), fakePlanner());
  const std::string ref = canonicalIndex(dir);
  // Corrupt one feasible trajectory, truncate one record, delete one trajectory.
  IndexLoadReport rep;
  const LibraryIndex idx = readLibraryIndex(dir + "/index.yaml", &rep, dir);
  ASSERT_GE(idx.entries.size(), 3u);
  fs::resize_file(dir + "/" + idx.entries[0].file, fs::file_size(dir + "/" + idx.entries[0].file) - 8);
  fs::resize_file(taskRecordPath(dir, idx.entries[1].id), 20);
  fs::remove(dir + "/" + idx.entries[2].file);
  const BuildReport r = buildLibrary(spec, quiet(dir), fakePlanner());
  EXPECT_EQ(r.planned, 3);
  EXPECT_EQ(canonicalIndex(dir), ref);
  // A budget change (--budget-scale) makes every record stale.
  BuildOptions o = quiet(dir);
  o.budget_scale = 2;
  EXPECT_EQ(buildLibrary(spec, o, fakePlanner()).planned, static_cast<long>(spec.tasks.size()));
}

TEST(LibraryBuild, PlannerExceptionsAreReportedAndRetriedNextRun) {
  const LibrarySpec spec = tinySpec();
  const std::string dir = freshDir("throws");
  const BuildReport r = buildLibrary(spec, quiet(dir), [](const LibraryTaskSpec& t, long b, int th) {
    if (t.id == "fj_003") throw std::runtime_error("solver exploded");
    return fakePlanner()(t, b, th);
  });
  ASSERT_EQ(r.errors.size(), 1u);
  EXPECT_NE(r.errors[0].find("fj_003"), std::string::npos);
  EXPECT_FALSE(fs::exists(taskRecordPath(dir, "fj_003")));
  EXPECT_FALSE(fs::exists(dir + "/index.yaml"));  // incomplete: only the partial index
  EXPECT_TRUE(fs::exists(dir + "/index.partial.yaml"));
  EXPECT_EQ(buildLibrary(spec, quiet(dir), fakePlanner()).planned, 1);
}

TEST(LibraryBuild, RetryInfeasibleReplansOnlyInfeasibleTasks) {
  const LibrarySpec spec = tinySpec();
  const std::string dir = freshDir("retry");
  const BuildReport first = buildLibrary(spec, quiet(dir), fakePlanner());
  ASSERT_GT(first.infeasible, 0);
  BuildOptions o = quiet(dir);
  o.retry_infeasible = true;
  const BuildReport again = buildLibrary(spec, o, fakePlanner());
  EXPECT_EQ(again.planned, first.infeasible);
  EXPECT_EQ(again.resumed, first.feasible);
}

// An infeasible search is restarted from the spec's further seeds; the entry records the seed whose plan it
// keeps, and feasible tasks keep their own seed and plan.
TEST(LibraryBuild, InfeasibleTasksAreRestartedFromFurtherSeeds) {
  LibrarySpec spec = tinySpec();
  const std::string plain_dir = freshDir("restarts_off"), restart_dir = freshDir("restarts_on");
  const BuildReport plain = buildLibrary(spec, quiet(plain_dir), fakePlanner());
  ASSERT_GT(plain.infeasible, 0);
  spec.restarts = 2;
  const BuildReport restarted = buildLibrary(spec, quiet(restart_dir), fakePlanner());
  EXPECT_LT(restarted.infeasible, plain.infeasible);
  IndexLoadReport report;
  const LibraryIndex a = readLibraryIndex(plain_dir + "/index.yaml", &report, plain_dir);
  const LibraryIndex b = readLibraryIndex(restart_dir + "/index.yaml", &report, restart_dir);
  auto byId = [](const LibraryIndex& idx, const std::string& id) -> const LibraryEntry* {
    for (const LibraryEntry& e : idx.entries)
      if (e.id == id) return &e;
    return nullptr;
  };
  for (const LibraryTaskSpec& t : spec.tasks) {
    const LibraryEntry* before = byId(a, t.id);
    const LibraryEntry* after = byId(b, t.id);
    ASSERT_TRUE(before && after) << t.id;
    if (before->feasible) {
      EXPECT_EQ(after->seed, t.seed) << t.id;
      EXPECT_EQ(after->optimal_energy_cost, before->optimal_energy_cost) << t.id;
    } else if (after->feasible) {
      EXPECT_TRUE(after->seed == restartSeed(t.seed, 1) || after->seed == restartSeed(t.seed, 2)) << t.id;
    }
  }
  // A rerun resumes every restarted task.
  EXPECT_EQ(buildLibrary(spec, quiet(restart_dir), fakePlanner()).resumed, static_cast<long>(spec.tasks.size()));
}

TEST(LibraryBuild, TwoBuildersOnOneDirectoryAreRefused) {
  const LibrarySpec spec = tinySpec();
  const std::string dir = freshDir("locked");
  std::string second_error;
  // The first build holds the lock while its planner runs; a second build into the same directory fails.
  const BuildReport r = buildLibrary(spec, quiet(dir), [&](const LibraryTaskSpec& t, long b, int th) {
    if (second_error.empty()) {
      try {
        buildLibrary(spec, quiet(dir), fakePlanner());
        second_error = "no error";
      } catch (const std::exception& e) {
        second_error = e.what();
      }
    }
    return fakePlanner()(t, b, th);
  });
  EXPECT_NE(second_error.find("another jump_planner library is building"), std::string::npos) << second_error;
  EXPECT_TRUE(r.errors.empty());
  // Released at the end: a rerun works.
  EXPECT_EQ(buildLibrary(spec, quiet(dir), fakePlanner()).resumed, static_cast<long>(spec.tasks.size()));
}

TEST(LibraryBuild, ShardFlagParsing) {
  int k = 0, n = 0;
  parseShard("2/8", &k, &n);
  EXPECT_EQ(k, 1);
  EXPECT_EQ(n, 8);
  for (const char* bad : {"0/3", "4/3", "3", "a/b", "1/0", "1/3x"}) EXPECT_THROW(parseShard(bad, &k, &n), std::invalid_argument) << bad;
}

}  // namespace
}  // namespace jump::planner
