// Loading a library directory: trajectories verified once at start-up; corrupt or missing files, duplicate
// ids and unknown families are reported while every valid entry stays usable.
#include <gtest/gtest.h>

#include <fstream>

#include "jump/trajectory_library.h"
#include "library_fixtures.h"

namespace jump {
namespace {
using testing_lib::freshDir;

JumpTask front(double d) {
  JumpTask t = defaultTask(JumpFamily::kFrontJump);
  t.distance = d;
  return t;
}

bool mentions(const IndexLoadReport& r, const std::string& id, const std::string& what) {
  for (const auto& e : r.errors)
    if (e.find("'" + id + "'") != std::string::npos && e.find(what) != std::string::npos) return true;
  return false;
}

TEST(LibraryLoad, BadEntriesAreReportedAndTheRestUsable) {
  const std::string dir = freshDir("load_bad");
  LibraryIndex idx;
  idx.robot = "mini_cheetah";
  const char* ids[] = {"good_a", "good_b", "corrupt", "missing", "dup", "dup", "alien", "infeasible"};
  for (int i = 0; i < 8; ++i) {
    LibraryEntry e = testing_lib::syntheticEntry(ids[i], front(0.3 + 0.05 * i), 10.0 + i);
    if (std::string(ids[i]) == "infeasible") {
      e.feasible = false;
      e.file = "tasks/infeasible.yaml";
    } else if (std::string(ids[i]) != "missing") {
      writeTrajectory(dir + "/" + e.file, testing_lib::syntheticTrajectory(i));
    }
    idx.entries.push_back(e);
  }
  std::string text = encodeLibraryIndex(idx);
  // An unknown family for 'alien'.
  const size_t at = text.find("family: front_jump", text.find("id: alien"));
  text.replace(at, 18, "family: moon_walk1");
  std::ofstream(dir + "/index.yaml") << text;
  // Flip one payload byte of 'corrupt': the CRC must catch it.
  {
    std::fstream f(dir + "/corrupt.traj", std::ios::in | std::ios::out | std::ios::binary);
    f.seekp(-9, std::ios::end);
    char c;
    f.read(&c, 1);
    f.seekp(-9, std::ios::end);
    c ^= 0x5a;
    f.write(&c, 1);
  }
  IndexLoadReport report;
  const TrajectoryLibrary lib = TrajectoryLibrary::load(dir, &report);
  // good_a, good_b and the first 'dup' load; the infeasible record is skipped silently.
  ASSERT_EQ(lib.size(), 3u);
  EXPECT_EQ(lib.entries()[0].id, "good_a");
  EXPECT_EQ(lib.entries()[1].id, "good_b");
  EXPECT_EQ(lib.entries()[2].id, "dup");
  EXPECT_EQ(report.errors.size(), 4u);
  EXPECT_TRUE(mentions(report, "corrupt", "checksum") || mentions(report, "corrupt", "crc") ||
              mentions(report, "corrupt", "CRC"))
      << ::testing::PrintToString(report.errors);
  EXPECT_TRUE(mentions(report, "missing", "cannot open")) << ::testing::PrintToString(report.errors);
  EXPECT_TRUE(mentions(report, "dup", "duplicate id")) << ::testing::PrintToString(report.errors);
  EXPECT_TRUE(mentions(report, "alien", "unknown family")) << ::testing::PrintToString(report.errors);
  // The valid entries are selectable.
  SelectorOptions opt;
  opt.tolerance = 0.2;  // 2 cm: only good_b (0.35 m) is in reach
  const Selection s = lib.select(front(0.35), opt);
  ASSERT_TRUE(s.ok) << s.reason;
  EXPECT_EQ(s.entry->id, "good_b");
}

TEST(LibraryLoad, TwoEntriesNamingOneFileKeepOnlyTheFirst) {
  // A hand-edited index pointing a back flip entry at a front jump's file would play the front jump.
  const std::string dir = freshDir("load_shared");
  LibraryIndex idx;
  idx.robot = "mini_cheetah";
  LibraryEntry a = testing_lib::syntheticEntry("front_a", front(0.3), 10.0);
  LibraryEntry b = testing_lib::syntheticEntry("other_b", front(0.5), 11.0);
  writeTrajectory(dir + "/" + a.file, testing_lib::syntheticTrajectory(0));
  b.file = a.file;
  idx.entries = {a, b};
  std::ofstream(dir + "/index.yaml") << encodeLibraryIndex(idx);
  IndexLoadReport report;
  const TrajectoryLibrary lib = TrajectoryLibrary::load(dir, &report);
  ASSERT_EQ(lib.size(), 1u);
  EXPECT_EQ(lib.entries()[0].id, "front_a");
  EXPECT_TRUE(mentions(report, "other_b", "is already entry 'front_a''s")) << ::testing::PrintToString(report.errors);
}

TEST(LibraryLoad, UnreadableIndexThrows) {
  const std::string dir = freshDir("load_none");
  IndexLoadReport report;
  EXPECT_THROW(TrajectoryLibrary::load(dir, &report), ConfigError);
  std::ofstream(dir + "/index.yaml") << "not: an index\n";
  EXPECT_THROW(TrajectoryLibrary::load(dir, &report), ConfigError);
}

TEST(LibraryLoad, LoadedTrajectoriesMatchTheFiles) {
  const std::string dir = freshDir("load_match");
  LibraryIndex idx;
  for (int i = 0; i < 5; ++i) {
    LibraryEntry e = testing_lib::syntheticEntry("e" + std::to_string(i), front(0.3 + 0.1 * i), 50.0 - i);
    writeTrajectory(dir + "/" + e.file, testing_lib::syntheticTrajectory(i));
    idx.entries.push_back(e);
  }
  idx.sortByEnergy();
  writeLibraryIndex(dir + "/index.yaml", idx);
  IndexLoadReport report;
  const TrajectoryLibrary lib = TrajectoryLibrary::load(dir, &report);
  EXPECT_TRUE(report.errors.empty());
  ASSERT_EQ(lib.size(), 5u);
  SelectorOptions opt;
  opt.tolerance = 0.5;
  const Selection s = lib.select(front(0.5), opt);
  ASSERT_TRUE(s.ok);
  EXPECT_EQ(s.entry->id, "e2");
  const Trajectory expected = testing_lib::syntheticTrajectory(2);
  ASSERT_EQ(s.trajectory->frames.size(), expected.frames.size());
  for (size_t i = 0; i < expected.frames.size(); ++i) EXPECT_EQ(s.trajectory->frames[i].q, expected.frames[i].q);
}

}  // namespace
}  // namespace jump
