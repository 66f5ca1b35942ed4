// Selector (paper III-E): within the family and obstacle layout the requested landing first - an exact match,
// else the least energy within the accuracy band, else the nearest within tolerance - certified first,
// refusals with distance and reason, conservative obstacle heights.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <random>
#include <utility>

#include "jump/trajectory_library.h"
#include "library_fixtures.h"

namespace jump {
namespace {
using testing_lib::syntheticEntry;
using testing_lib::syntheticTrajectory;

JumpTask frontJump(double d) {
  JumpTask t = defaultTask(JumpFamily::kFrontJump);
  t.distance = d;
  return t;
}

JumpTask frontJumpOver(double d, double h, double start = 0.3, double end = 0.36) {
  JumpTask t = frontJump(d);
  Obstacle o;
  o.kind = Obstacle::Kind::kGround;
  o.start = start;
  o.end = end;
  o.height = h;
  t.addObstacle(o);
  return t;
}

struct Builder {
  std::vector<LibraryEntry> entries;
  std::vector<Trajectory> trajectories;
  LibraryEntry& add(const std::string& id, const JumpTask& task, double energy) {
    entries.push_back(syntheticEntry(id, task, energy));
    trajectories.push_back(syntheticTrajectory(static_cast<double>(entries.size())));
    return entries.back();
  }
  TrajectoryLibrary build() { return TrajectoryLibrary::fromEntries(entries, trajectories); }
};

TEST(Selector, PicksTheNearestWhenOnlyOneIsWithinTolerance) {
  Builder b;
  b.add("d30", frontJump(0.30), 20);
  b.add("d50", frontJump(0.50), 30);
  b.add("d70", frontJump(0.70), 40);
  const TrajectoryLibrary lib = b.build();
  SelectorOptions opt;
  opt.tolerance = 0.5;  // 5 cm at the default 0.1 m distance scale
  const Selection s = lib.select(frontJump(0.52), opt);
  ASSERT_TRUE(s.ok) << s.reason;
  EXPECT_EQ(s.entry->id, "d50");
  EXPECT_NEAR(s.distance, 0.2, 1e-9);  // 2 cm / 0.1 m
  // The trajectory returned is the chosen entry's (the second added: salt 2).
  ASSERT_NE(s.trajectory, nullptr);
  ASSERT_EQ(s.trajectory->frames.size(), 20u);
  EXPECT_EQ(s.trajectory->frames[0].q[0], syntheticTrajectory(2).frames[0].q[0]);
}

TEST(Selector, OutsideTheAccuracyBandTheNearestWinsNotTheCheapest) {
  Builder b;
  b.add("near_costly", frontJump(0.50), 35);
  b.add("further_cheap", frontJump(0.56), 25);
  b.add("far_cheapest", frontJump(0.90), 5);
  const TrajectoryLibrary lib = b.build();
  SelectorOptions opt;
  opt.tolerance = 1.0;  // 10 cm
  // 2.5 and 3.5 cm off: nothing within the 2 cm band, so the nearer, though 10 J dearer.
  Selection s = lib.select(frontJump(0.525), opt);
  ASSERT_TRUE(s.ok);
  EXPECT_EQ(s.rule, SelectionRule::kNearest);
  EXPECT_EQ(s.entry->id, "near_costly");
  EXPECT_NEAR(s.distance, 0.25, 1e-9);
  s = lib.select(frontJump(0.535), opt);
  ASSERT_TRUE(s.ok);
  EXPECT_EQ(s.entry->id, "further_cheap");
}

TEST(Selector, WithinTheAccuracyBandTheLeastEnergyWins) {
  Builder b;
  b.add("d50_costly", frontJump(0.50), 35);
  b.add("d515_cheap", frontJump(0.515), 25);
  b.add("d60_cheapest", frontJump(0.60), 5);  // within tolerance, outside the band
  const TrajectoryLibrary lib = b.build();
  Selection s = lib.select(frontJump(0.503), SelectorOptions{});
  ASSERT_TRUE(s.ok);
  EXPECT_EQ(s.rule, SelectionRule::kWithinAccuracy);
  EXPECT_EQ(s.entry->id, "d515_cheap");
  EXPECT_NEAR(s.distance, 0.12, 1e-9);
  // A band the user narrows to 1 cm holds only d50_costly.
  SelectorOptions narrow;
  narrow.accuracy_distance_m = 0.01;
  s = lib.select(frontJump(0.503), narrow);
  ASSERT_TRUE(s.ok);
  EXPECT_EQ(s.rule, SelectionRule::kWithinAccuracy);
  EXPECT_EQ(s.entry->id, "d50_costly");
  // Every feature must be within its own accuracy: 3 deg of rotation is outside the 2 deg band.
  Builder r;
  JumpTask turned = frontJump(0.50);
  turned.rotation = 3 * M_PI / 180;
  r.add("turned_cheap", turned, 10);
  r.add("straight", frontJump(0.52), 30);
  s = r.build().select(frontJump(0.50), SelectorOptions{});
  ASSERT_TRUE(s.ok);
  EXPECT_EQ(s.entry->id, "straight");
}

TEST(Selector, AnExactMatchWinsOverACheaperEntryInTheBand) {
  Builder b;
  b.add("cheap_1cm_off", frontJump(0.51), 20);
  b.add("exact", frontJump(0.50), 30);
  b.add("exact_costlier", frontJump(0.50), 31);
  const Selection s = b.build().select(frontJump(0.50), SelectorOptions{});
  ASSERT_TRUE(s.ok);
  EXPECT_EQ(s.rule, SelectionRule::kExact);
  EXPECT_EQ(s.entry->id, "exact");
  EXPECT_EQ(s.distance, 0.0);
  EXPECT_STREQ(selectionRuleName(s.rule), "exact");
}

// The small library's demo case: the back flip in place against back_flip_001 (planned 0.1 m forward, 0.17 J
// cheaper), which a least-energy-within-tolerance rule would choose although it lands 0.1 m from the target.
TEST(Selector, TheInPlaceBackFlipBeatsACheaperNeighbourATenthOfAMetreOff) {
  Builder b;
  JumpTask forward = defaultTask(JumpFamily::kBackFlip);
  forward.distance = 0.1;
  JumpTask behind = forward;
  behind.distance = -0.2;
  b.add("back_flip_000", behind, 60.0);
  b.add("back_flip_001", forward, 63.62);
  b.add("showcase_back_flip", defaultTask(JumpFamily::kBackFlip), 63.78);
  const TrajectoryLibrary lib = b.build();
  Selection s = lib.select(defaultTask(JumpFamily::kBackFlip), SelectorOptions{});
  ASSERT_TRUE(s.ok) << s.reason;
  EXPECT_EQ(s.entry->id, "showcase_back_flip");
  EXPECT_EQ(s.rule, SelectionRule::kExact);
  // 1 cm forward: in the band of the in-place flip only.
  JumpTask near = defaultTask(JumpFamily::kBackFlip);
  near.distance = 0.01;
  s = lib.select(near, SelectorOptions{});
  ASSERT_TRUE(s.ok);
  EXPECT_EQ(s.entry->id, "showcase_back_flip");
  EXPECT_EQ(s.rule, SelectionRule::kWithinAccuracy);
  // 4 cm forward: the nearest, not back_flip_001 6 cm away.
  near.distance = 0.04;
  s = lib.select(near, SelectorOptions{});
  ASSERT_TRUE(s.ok);
  EXPECT_EQ(s.entry->id, "showcase_back_flip");
  EXPECT_EQ(s.rule, SelectionRule::kNearest);
}

TEST(Selector, RefusesAFarTaskWithTheNearestDistance) {
  Builder b;
  b.add("d30", frontJump(0.30), 20);
  const TrajectoryLibrary lib = b.build();
  SelectorOptions opt;
  opt.tolerance = 1.0;
  const Selection s = lib.select(frontJump(0.80), opt);
  EXPECT_FALSE(s.ok);
  EXPECT_EQ(s.entry, nullptr);
  EXPECT_EQ(s.trajectory, nullptr);
  EXPECT_NEAR(s.distance, 5.0, 1e-9);
  EXPECT_NE(std::strstr(s.reason, "too far"), nullptr) << s.reason;
  EXPECT_EQ(s.rule, SelectionRule::kNone);
  // The cheaper entry beyond the tolerance is never chosen, and with both beyond it the task is refused.
  Builder c;
  c.add("inside", frontJump(0.40), 10);
  c.add("beyond", frontJump(0.62), 5);
  const TrajectoryLibrary two = c.build();
  const Selection t = two.select(frontJump(0.495), opt);  // 9.5 and 12.5 cm off
  ASSERT_TRUE(t.ok);
  EXPECT_EQ(t.entry->id, "inside");
  EXPECT_EQ(t.rule, SelectionRule::kNearest);
  const Selection u = two.select(frontJump(0.51), opt);  // 11 cm from both
  EXPECT_FALSE(u.ok);
  EXPECT_NE(std::strstr(u.reason, "too far"), nullptr) << u.reason;
}

// The sweep's early stops against the rule written out over every entry: random front jumps over a ground
// obstacle on a 5 mm / 1 cm grid (so exact matches, band members and ties occur), mixed certification.
struct Reference {
  const std::vector<LibraryEntry>* entries;
  SelectorOptions opt;
  // Returns the entry index chosen (-1: refused) and its rule.
  std::pair<int, SelectionRule> select(const JumpTask& task) const {
    const TaskFeatures q = taskFeatures(task);
    const double scale[kNumTaskFeatures] = {opt.distance_scale_m, opt.rotation_scale_rad, opt.height_scale_m,
                                            opt.position_scale_m, opt.height_scale_m,     opt.position_scale_m,
                                            opt.position_scale_m, opt.height_scale_m,     opt.position_scale_m,
                                            opt.position_scale_m};
    const double acc[kNumTaskFeatures] = {opt.accuracy_distance_m, opt.accuracy_rotation_rad, opt.accuracy_height_m,
                                          opt.accuracy_position_m, opt.accuracy_height_m,     opt.accuracy_position_m,
                                          opt.accuracy_position_m, opt.accuracy_height_m,     opt.accuracy_position_m,
                                          opt.accuracy_position_m};
    for (const bool certified_class : {true, false}) {
      if (!certified_class && opt.require_certified) break;
      int exact = -1, band = -1, nearest = -1;
      double exact_d2 = 0, band_d2 = 0, nearest_d2 = 0;
      for (int i = 0; i < static_cast<int>(entries->size()); ++i) {
        const LibraryEntry& e = (*entries)[i];
        const bool cert = e.has_certification && e.certification.certified;
        if (e.has_certification && !cert) continue;
        if (cert != certified_class) continue;
        const TaskFeatures f = taskFeatures(e.task);
        if (e.task.family != task.family || f.layout != q.layout) continue;
        double d2 = 0;
        bool same = true, in_band = true;
        for (int k = 0; k < kNumTaskFeatures; ++k) {
          const double diff = std::abs(f.value[k] - q.value[k]);
          d2 += (diff / scale[k]) * (diff / scale[k]);
          same = same && diff <= 1e-9;
          in_band = in_band && diff <= acc[k] + 1e-9;
        }
        if (d2 > opt.tolerance * opt.tolerance || f.value[4] < q.value[4] - 1e-9) continue;
        const double en = e.optimal_energy_cost;
        auto cheaper = [&](int j, double dj) {
          const double ej = (*entries)[j].optimal_energy_cost;
          return en < ej || (en == ej && (d2 < dj || (d2 == dj && i < j)));
        };
        if (same && (exact < 0 || cheaper(exact, exact_d2))) exact = i, exact_d2 = d2;
        if (in_band && (band < 0 || cheaper(band, band_d2))) band = i, band_d2 = d2;
        if (nearest < 0 || d2 < nearest_d2 || (d2 == nearest_d2 && cheaper(nearest, nearest_d2)))
          nearest = i, nearest_d2 = d2;
      }
      if (exact >= 0) return {exact, SelectionRule::kExact};
      if (band >= 0) return {band, SelectionRule::kWithinAccuracy};
      if (nearest >= 0) return {nearest, SelectionRule::kNearest};
    }
    return {-1, SelectionRule::kNone};
  }
};

TEST(Selector, TheSweepAgreesWithTheRuleOverEveryEntry) {
  std::mt19937_64 rng(17);
  auto grid = [&](double lo, double hi, double step) {
    return lo + step * std::uniform_int_distribution<int>(0, static_cast<int>((hi - lo) / step + 0.5))(rng);
  };
  auto randomTask = [&] {
    const double d = grid(0.30, 0.60, 0.005), start = grid(0.10, 0.20, 0.01);
    return frontJumpOver(d, grid(0.05, 0.15, 0.01), start, start + 0.05);
  };
  for (const bool with_certificates : {false, true}) {
    Builder b;
    for (int i = 0; i < 600; ++i) {
      LibraryEntry& e = b.add("e" + std::to_string(i), randomTask(), std::uniform_real_distribution<double>(10, 40)(rng));
      const int c = with_certificates ? static_cast<int>(rng() % 3) : 0;
      e.has_certification = c > 0;
      e.certification.certified = c == 1;
    }
    const TrajectoryLibrary lib = b.build();
    Reference ref{&b.entries, SelectorOptions{}};
    int rules[4] = {0, 0, 0, 0};
    for (int n = 0; n < 3000; ++n) {
      ref.opt.require_certified = with_certificates && n % 2 == 0;
      const JumpTask q = n % 3 == 0 ? b.entries[rng() % b.entries.size()].task : randomTask();
      const Selection s = lib.select(q, ref.opt);
      const auto expected = ref.select(q);
      ASSERT_EQ(s.rule, expected.second) << "query " << n;
      ++rules[static_cast<int>(s.rule)];
      if (expected.first < 0) {
        EXPECT_FALSE(s.ok);
        continue;
      }
      ASSERT_TRUE(s.ok);
      EXPECT_EQ(s.entry->id, b.entries[expected.first].id) << "query " << n;
    }
    for (int r = 1; r < 4; ++r) EXPECT_GT(rules[r], 0) << "rule " << selectionRuleName(static_cast<SelectionRule>(r));
  }
}

TEST(Selector, NeverCrossesFamilies) {
  Builder b;
  b.add("front", frontJump(0.3), 20);
  const TrajectoryLibrary lib = b.build();
  JumpTask rear = defaultTask(JumpFamily::kRearJump);
  const Selection s = lib.select(rear, SelectorOptions{});
  EXPECT_FALSE(s.ok);
  EXPECT_STREQ(s.reason, "no entry for family");
  // Left flip vs right flip: same |rotation|, opposite signs, different families.
  Builder c;
  c.add("left", defaultTask(JumpFamily::kLeftFlip), 30);
  EXPECT_FALSE(c.build().select(defaultTask(JumpFamily::kRightFlip), SelectorOptions{}).ok);
}

TEST(Selector, RotationSignMattersWithinYawSpin) {
  Builder b;
  JumpTask ccw = defaultTask(JumpFamily::kYawSpin);
  ccw.rotation = M_PI;
  JumpTask cw = ccw;
  cw.rotation = -M_PI;
  b.add("ccw", ccw, 20);
  b.add("cw", cw, 25);
  const TrajectoryLibrary lib = b.build();
  const Selection s = lib.select(cw, SelectorOptions{});
  ASSERT_TRUE(s.ok);
  EXPECT_EQ(s.entry->id, "cw");
  EXPECT_EQ(s.distance, 0.0);
}

TEST(Selector, PrefersCertifiedAndCanRequireIt) {
  Builder b;
  b.add("uncertified_cheap", frontJump(0.50), 20);
  LibraryEntry& c = b.add("certified", frontJump(0.52), 30);
  c.has_certification = true;
  c.certification.certified = true;
  LibraryEntry& f = b.add("failed_cheapest", frontJump(0.50), 10);
  f.has_certification = true;
  f.certification.certified = false;
  const TrajectoryLibrary lib = b.build();
  SelectorOptions opt;
  Selection s = lib.select(frontJump(0.50), opt);
  ASSERT_TRUE(s.ok);
  EXPECT_EQ(s.entry->id, "certified");  // certified beats cheaper uncertified; failed never chosen
  // Without a certified one in reach: the uncertified one, unless certification is required.
  s = lib.select(frontJump(0.41), opt);
  ASSERT_TRUE(s.ok);
  EXPECT_EQ(s.entry->id, "uncertified_cheap");
  opt.require_certified = true;
  s = lib.select(frontJump(0.41), opt);
  EXPECT_FALSE(s.ok);
  EXPECT_STREQ(s.reason, "no certified entry within tolerance");
  EXPECT_NEAR(s.distance, 0.9, 1e-9);
}

TEST(Selector, CertificationGatesEveryRule) {
  Builder b;
  b.add("exact_uncertified", frontJump(0.50), 20);
  LibraryEntry& band = b.add("band_certified", frontJump(0.515), 30);
  band.has_certification = true;
  band.certification.certified = true;
  band.certification.success_rate = 0.90;
  LibraryEntry& far = b.add("far_certified", frontJump(0.57), 40);
  far.has_certification = true;
  far.certification.certified = true;
  far.certification.success_rate = 1.0;
  const TrajectoryLibrary lib = b.build();
  SelectorOptions opt;
  // A certified entry in the band beats the uncertified exact match.
  Selection s = lib.select(frontJump(0.50), opt);
  ASSERT_TRUE(s.ok);
  EXPECT_EQ(s.entry->id, "band_certified");
  EXPECT_EQ(s.rule, SelectionRule::kWithinAccuracy);
  // min_success_rate, where certificates are required, drops it: the certified entry further off, the nearest.
  opt.require_certified = true;
  opt.min_success_rate = 0.95;
  s = lib.select(frontJump(0.50), opt);
  ASSERT_TRUE(s.ok);
  EXPECT_EQ(s.entry->id, "far_certified");
  EXPECT_EQ(s.rule, SelectionRule::kNearest);
  // Nothing certified within tolerance that reaches the rate: refused, even with an exact match present.
  opt.tolerance = 0.5;
  s = lib.select(frontJump(0.50), opt);
  EXPECT_FALSE(s.ok);
  EXPECT_EQ(s.rule, SelectionRule::kNone);
  EXPECT_STREQ(s.reason, "no certified entry within tolerance reaches min_success_rate");
}

TEST(Selector, FailedCertificationIsNeverChosen) {
  Builder b;
  LibraryEntry& f = b.add("failed", frontJump(0.50), 10);
  f.has_certification = true;
  f.certification.certified = false;
  const Selection s = b.build().select(frontJump(0.50), SelectorOptions{});
  EXPECT_FALSE(s.ok);
  EXPECT_STREQ(s.reason, "every entry within tolerance failed certification");
}

TEST(Selector, ObstacleLayoutMustMatch) {
  Builder b;
  b.add("plain", frontJump(0.8), 20);
  const TrajectoryLibrary lib = b.build();
  const Selection s = lib.select(frontJumpOver(0.8, 0.1), SelectorOptions{});
  EXPECT_FALSE(s.ok);
  EXPECT_NE(std::strstr(s.reason, "obstacle layout"), nullptr) << s.reason;
}

TEST(Selector, ConservativeObstaclesRefuseALowerPlannedObstacle) {
  Builder b;
  b.add("over20_cheap", frontJumpOver(0.8, 0.20), 30);
  b.add("over25", frontJumpOver(0.8, 0.25), 40);
  b.add("over30", frontJumpOver(0.8, 0.30), 50);
  const TrajectoryLibrary lib = b.build();
  SelectorOptions opt;
  opt.tolerance = 1.5;  // 7.5 cm of height at the 5 cm scale: all three in reach of a 24 cm task
  Selection s = lib.select(frontJumpOver(0.8, 0.24), opt);
  ASSERT_TRUE(s.ok);
  EXPECT_EQ(s.entry->id, "over25");  // cheapest that is at least as tall
  // A 32 cm task: nothing within tolerance is tall enough.
  s = lib.select(frontJumpOver(0.8, 0.32), opt);
  EXPECT_FALSE(s.ok);
  EXPECT_STREQ(s.reason, "no entry within tolerance clears the task's obstacles");
  // Switched off, the lower one may be chosen: with a band holding all three, the cheapest.
  opt.conservative_obstacles = false;
  opt.accuracy_height_m = 0.1;
  s = lib.select(frontJumpOver(0.8, 0.24), opt);
  ASSERT_TRUE(s.ok);
  EXPECT_EQ(s.entry->id, "over20_cheap");
}

TEST(Selector, ObstaclePositionCountsInTheDistance) {
  Builder b;
  b.add("at30", frontJumpOver(0.8, 0.2, 0.30, 0.36), 30);
  const TrajectoryLibrary lib = b.build();
  const Selection s = lib.select(frontJumpOver(0.8, 0.2, 0.33, 0.39), SelectorOptions{});
  ASSERT_TRUE(s.ok);
  EXPECT_NEAR(s.distance, std::sqrt(2 * 0.3 * 0.3), 1e-9);  // start and end 3 cm off at 0.1 m scale
}

TEST(Selector, InfeasibleEntriesAreKeptButNeverChosen) {
  Builder b;
  LibraryEntry& e = b.add("infeasible", frontJump(0.5), 1);
  e.feasible = false;
  const TrajectoryLibrary lib = b.build();
  EXPECT_EQ(lib.size(), 1u);
  EXPECT_FALSE(lib.select(frontJump(0.5), SelectorOptions{}).ok);
}

TEST(Selector, FromEntriesRefusesMismatchedSizes) {
  std::vector<LibraryEntry> entries = {syntheticEntry("a", frontJump(0.5), 1)};
  EXPECT_THROW(TrajectoryLibrary::fromEntries(entries, {}), std::invalid_argument);
}

TEST(Selector, EmptyLibraryRefuses) {
  const TrajectoryLibrary lib;
  EXPECT_FALSE(lib.select(frontJump(0.5), SelectorOptions{}).ok);
}

TEST(Selector, BadOptionsAreRefusedNotCrashed) {
  Builder b;
  b.add("a", frontJump(0.5), 1);
  SelectorOptions opt;
  opt.height_scale_m = 0;
  EXPECT_FALSE(b.build().select(frontJump(0.5), opt).ok);
  opt = SelectorOptions{};
  opt.accuracy_rotation_rad = -0.1;
  EXPECT_FALSE(b.build().select(frontJump(0.5), opt).ok);
  opt.accuracy_rotation_rad = std::nan("");
  EXPECT_FALSE(b.build().select(frontJump(0.5), opt).ok);
}

}  // namespace
}  // namespace jump
