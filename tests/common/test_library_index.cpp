// Library index: round trip, sort order, and bad entries refused one by one while the rest stay usable.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <limits>

#include "jump/library_index.h"
#include "jump/trajectory_library.h"

namespace jump {
namespace {

LibraryEntry makeEntry(const std::string& id, JumpFamily fam, double energy) {
  LibraryEntry e;
  e.id = id;
  e.task = defaultTask(fam);
  e.file = id + ".traj";
  e.feasible = true;
  e.pos_d = Vec3(0.4, 0, 0.3);
  e.rpy_d = Vec3(0, -6.283185307179586, 0);
  e.optimal_energy_cost = energy;
  e.optimal_design = {0.1, 0.2, 0.3, 0.4};
  e.optimal_3phase_time = Vec3(0.25, 0.2, 0.4);
  e.solver = "lshade";
  e.seed = 42;
  e.evaluations = 1234;
  e.seconds = 0.5;
  return e;
}

TEST(LibraryIndex, RoundTripKeepsEveryField) {
  LibraryIndex idx;
  idx.robot = "mini_cheetah";
  LibraryEntry a = makeEntry("a", JumpFamily::kBackFlip, 60.5);
  Obstacle o;
  o.kind = Obstacle::Kind::kAerial;
  o.start = 0.2;
  o.end = 0.3;
  o.height = 0.5;
  a.task.family = JumpFamily::kFrontJump;
  a.task.rotation = 0;
  a.task.distance = 0.6;
  a.task.addObstacle(o);
  a.has_certification = true;
  a.certification.certified = true;
  a.certification.landing_position_error_m = 0.03;
  idx.entries.push_back(a);
  idx.entries.push_back(makeEntry("b", JumpFamily::kYawSpin, 20));
  IndexLoadReport report;
  const LibraryIndex r = decodeLibraryIndex(encodeLibraryIndex(idx), &report);
  EXPECT_TRUE(report.errors.empty());
  ASSERT_EQ(r.entries.size(), 2u);
  const LibraryEntry& e = r.entries[0];
  EXPECT_EQ(e.id, "a");
  EXPECT_EQ(e.task.family, JumpFamily::kFrontJump);
  ASSERT_EQ(e.task.num_obstacles, 1);
  EXPECT_EQ(e.task.obstacles[0].kind, Obstacle::Kind::kAerial);
  EXPECT_EQ(e.task.obstacles[0].height, 0.5);
  EXPECT_EQ(e.optimal_design, a.optimal_design);
  EXPECT_EQ(e.rpy_d, a.rpy_d);
  EXPECT_EQ(e.optimal_energy_cost, 60.5);
  EXPECT_TRUE(e.has_certification);
  EXPECT_TRUE(e.certification.certified);
  EXPECT_EQ(e.certification.landing_position_error_m, 0.03);
  EXPECT_FALSE(r.entries[1].has_certification);
}

TEST(LibraryIndex, RobustCertificationRoundTripsWithFullWidthSeeds) {
  LibraryIndex idx;
  LibraryEntry a = makeEntry("a", JumpFamily::kBackFlip, 60.5);
  a.seed = 18000000000000000000ull;  // above INT64_MAX: task seeds use the full 64 bits
  a.has_certification = true;
  CertificationRecord& c = a.certification;
  c.certified = c.certified_tight = c.stood_after = true;
  c.rollouts = 20;
  c.seed = 17000000000000000001ull;
  c.success_rate = 0.95;
  c.success_rate_tight = 0.5;
  c.worst_landing_position_error_m = 0.09;
  c.judge_crc = 4146589748u;
  idx.entries.push_back(a);
  IndexLoadReport report;
  const LibraryIndex r = decodeLibraryIndex(encodeLibraryIndex(idx), &report);
  ASSERT_TRUE(report.errors.empty()) << report.errors.front();
  ASSERT_EQ(r.entries.size(), 1u);
  EXPECT_EQ(r.entries[0].seed, a.seed);
  EXPECT_EQ(r.entries[0].certification.seed, c.seed);
  EXPECT_EQ(r.entries[0].certification.rollouts, 20);
  EXPECT_EQ(r.entries[0].certification.success_rate, 0.95);
  EXPECT_EQ(r.entries[0].certification.judge_crc, c.judge_crc);
  EXPECT_EQ(encodeLibraryIndex(r), encodeLibraryIndex(idx));
}

// An entry with `from` replaced by `to` is refused naming `expected`; the other entry stays.
void expectEntryRefused(const std::string& from, const std::string& to, const std::string& expected) {
  LibraryIndex idx;
  LibraryEntry a = makeEntry("a", JumpFamily::kBackFlip, 60.5);
  a.has_certification = true;
  idx.entries = {a, makeEntry("b", JumpFamily::kFrontJump, 10)};
  std::string text = encodeLibraryIndex(idx);
  const size_t at = text.find(from);
  ASSERT_NE(at, std::string::npos) << from;
  text.replace(at, from.size(), to);
  IndexLoadReport report;
  const LibraryIndex r = decodeLibraryIndex(text, &report);
  ASSERT_EQ(report.errors.size(), 1u) << from << " -> " << to;
  EXPECT_NE(report.errors[0].find(expected), std::string::npos) << report.errors[0];
  EXPECT_EQ(r.entries.size(), 1u);
}

TEST(LibraryIndex, AnEntryWithAMisspeltKeyIsRefusedByItsPath) {
  expectEntryRefused("    seconds:", "    second: 1\n    seconds:", "entry 0 'a': unknown key second");
  expectEntryRefused("      rollouts:", "      rolouts: 1\n      rollouts:", "unknown key certification.rolouts");
  expectEntryRefused("      landing_height:", "      landing_hight: 0\n      landing_height:",
                     "unknown key task.landing_hight");
}

TEST(LibraryIndex, AnEntryWithANonNumberIsRefusedNeverZero) {
  expectEntryRefused("optimal_energy_cost: 60.5", "optimal_energy_cost: cheap", "optimal_energy_cost is not a number");
  expectEntryRefused("evaluations: 1234", "evaluations: 1234.5", "evaluations is not an integer");
  expectEntryRefused("seed: 42", "seed: -42", "seed is not an integer");
  expectEntryRefused("pos_d: [0.40000000000000002, 0,", "pos_d: [0.40000000000000002, zero,",
                     "pos_d[1] is not a number");
}

TEST(LibraryIndex, SortPutsFeasibleFirstByEnergy) {
  LibraryIndex idx;
  idx.entries = {makeEntry("x", JumpFamily::kBackFlip, 50), makeEntry("y", JumpFamily::kBackFlip, 10),
                 makeEntry("z", JumpFamily::kBackFlip, 5)};
  idx.entries[2].feasible = false;
  idx.sortByEnergy();
  EXPECT_EQ(idx.entries[0].id, "y");
  EXPECT_EQ(idx.entries[1].id, "x");
  EXPECT_EQ(idx.entries[2].id, "z");
}

TEST(LibraryIndex, BadEntriesAreRefusedAndTheRestKept) {
  LibraryIndex idx;
  idx.entries = {makeEntry("good", JumpFamily::kBackFlip, 1), makeEntry("dup", JumpFamily::kBackFlip, 2),
                 makeEntry("dup", JumpFamily::kBackFlip, 3), makeEntry("nofield", JumpFamily::kBackFlip, 4),
                 makeEntry("badfam", JumpFamily::kBackFlip, 5), makeEntry("missingfile", JumpFamily::kBackFlip, 6)};
  std::string text = encodeLibraryIndex(idx);
  // Remove one required field of entry 'nofield' and give 'badfam' an unknown family.
  const size_t at = text.find("id: nofield");
  const size_t line = text.rfind('\n', text.find("optimal_energy_cost", at));
  text.erase(line, text.find('\n', line + 1) - line);
  const size_t bf = text.find("family: back_flip", text.find("id: badfam"));
  text.replace(bf, 17, "family: moon_walk");
  const std::string dir = ::testing::TempDir() + "/lib_index_test";
  ASSERT_EQ(std::system(("mkdir -p " + dir).c_str()), 0);
  for (const char* f : {"good.traj", "dup.traj", "nofield.traj", "badfam.traj"}) std::ofstream(dir + "/" + f) << "x";
  IndexLoadReport report;
  const LibraryIndex r = decodeLibraryIndex(text, &report, dir);
  ASSERT_EQ(r.entries.size(), 2u);
  EXPECT_EQ(r.entries[0].id, "good");
  EXPECT_EQ(r.entries[1].id, "dup");
  ASSERT_EQ(report.errors.size(), 4u);
  EXPECT_NE(report.errors[0].find("'dup': duplicate id"), std::string::npos) << report.errors[0];
  EXPECT_NE(report.errors[1].find("'nofield': missing field 'optimal_energy_cost'"), std::string::npos)
      << report.errors[1];
  EXPECT_NE(report.errors[2].find("unknown family 'moon_walk'"), std::string::npos) << report.errors[2];
  EXPECT_NE(report.errors[3].find("names missing file 'missingfile.traj'"), std::string::npos) << report.errors[3];
}

// A fuzz_library_index finding: an id with bytes that are not UTF-8, if accepted, is written back changed
// (U+FFFD), so a library rewritten by merge or certification would rename the entry. Ids and file names must
// be what the builder makes (letters, digits, '_', '-', '.'); a refused id is quoted printable.
TEST(LibraryIndex, IdsAndFileNamesOutsideThePlainAlphabetAreRefused) {
  LibraryIndex idx;
  idx.robot = "mini_cheetah";
  idx.entries = {makeEntry("good", JumpFamily::kBackFlip, 1), makeEntry("bad1", JumpFamily::kBackFlip, 2),
                 makeEntry("bad2", JumpFamily::kBackFlip, 3), makeEntry("bad3", JumpFamily::kBackFlip, 4),
                 makeEntry("sub", JumpFamily::kBackFlip, 5)};
  idx.entries[4].file = "tasks/sub.yaml";
  std::string text = encodeLibraryIndex(idx);
  auto replace = [&](const std::string& from, const std::string& to) {
    const size_t at = text.find(from);
    ASSERT_NE(at, std::string::npos) << from;
    text.replace(at, from.size(), to);
  };
  replace("id: bad1", "id: \"\\xff\\x06ck\"");  // YAML escapes: U+00FF and a control character
  replace("file: bad2.traj", "file: \"a\\x1b[2Jb.traj\"");  // a terminal control sequence
  replace("file: bad3.traj", "file: .hidden/x.traj");
  IndexLoadReport report;
  const LibraryIndex got = decodeLibraryIndex(text, &report);
  ASSERT_EQ(got.entries.size(), 2u);
  EXPECT_EQ(got.entries[0].id, "good");
  EXPECT_EQ(got.entries[1].file, "tasks/sub.yaml");
  ASSERT_EQ(report.errors.size(), 3u);
  EXPECT_NE(report.errors[0].find("\\x06ck'"), std::string::npos) << report.errors[0];  // quoted printable
  EXPECT_NE(report.errors[0].find("id must be"), std::string::npos) << report.errors[0];
  EXPECT_NE(report.errors[1].find("plain name"), std::string::npos) << report.errors[1];
  EXPECT_NE(report.errors[2].find("plain name"), std::string::npos) << report.errors[2];
}

// Found by fuzz_library_load (ASan): a task whose feature differences overflow to infinity left the nearest
// distance infinite, so the selector's sweep never stopped and read past the bucket's last row.
TEST(TrajectoryLibrarySelect, HugeTaskValuesAndInfiniteToleranceEndTheSweep) {
  std::vector<LibraryEntry> entries;
  std::vector<Trajectory> trajectories;
  for (int i = 0; i < 3; ++i) {
    entries.push_back(makeEntry("e" + std::to_string(i), JumpFamily::kFrontJump, 1.0 + i));
    entries.back().task = defaultTask(JumpFamily::kFrontJump);
    entries.back().task.distance = 0.2 + 0.1 * i;
    Trajectory t;
    t.frames.resize(2);
    t.frames[1].t = 0.005;
    trajectories.push_back(t);
  }
  const TrajectoryLibrary lib = TrajectoryLibrary::fromEntries(entries, trajectories);
  for (double d : {1e300, -1e300, 1.7e308, std::numeric_limits<double>::infinity(), 0.3}) {
    JumpTask task = defaultTask(JumpFamily::kFrontJump);
    task.distance = d;
    SelectorOptions opt;
    const Selection s = lib.select(task, opt);
    EXPECT_EQ(s.ok, d == 0.3) << d << ": " << s.reason;
    opt.tolerance = std::numeric_limits<double>::infinity();
    const Selection any = lib.select(task, opt);
    if (std::isfinite(d) && std::abs(d) < 1e200) {
      EXPECT_TRUE(any.ok) << d;
    }
  }
}

TEST(LibraryIndex, NotAnIndexThrows) {
  IndexLoadReport report;
  EXPECT_THROW(decodeLibraryIndex("just: text", &report), ConfigError);
  EXPECT_THROW(decodeLibraryIndex("{{{", &report), ConfigError);
  EXPECT_THROW(readLibraryIndex("/nonexistent/index.yaml", &report), ConfigError);
  // A header scalar of the wrong type is a ConfigError too, not a bare yaml-cpp conversion error.
  EXPECT_THROW(decodeLibraryIndex("format: jump_library_index\nversion: abc\nentries: []\n", &report), ConfigError);
  EXPECT_THROW(decodeLibraryIndex("format: [x]\nversion: 1\nentries: []\n", &report), ConfigError);
}

TEST(LibraryIndex, AnOversizedOrNonFiniteDesignIsRefusedPerEntry) {
  LibraryIndex idx;
  idx.entries = {makeEntry("good", JumpFamily::kBackFlip, 1), makeEntry("huge", JumpFamily::kBackFlip, 2),
                 makeEntry("nan", JumpFamily::kBackFlip, 3)};
  idx.entries[1].optimal_design.assign(100000, 0.5);  // anchored and aliased into every entry, a bomb
  idx.entries[2].optimal_design = {0.1, std::nan(""), 0.3};
  IndexLoadReport report;
  const LibraryIndex r = decodeLibraryIndex(encodeLibraryIndex(idx), &report);
  ASSERT_EQ(r.entries.size(), 1u);
  EXPECT_EQ(r.entries[0].id, "good");
  ASSERT_EQ(report.errors.size(), 2u);
  EXPECT_NE(report.errors[0].find("'huge': optimal_design has 100000 values (at most 64)"), std::string::npos)
      << report.errors[0];
  EXPECT_NE(report.errors[1].find("'nan': optimal_design holds a non-finite value"), std::string::npos)
      << report.errors[1];
}

}  // namespace
}  // namespace jump
