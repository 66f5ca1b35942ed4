#include "jump/trajectory_library.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <stdexcept>

#include "jump/trajectory_plausibility.h"

namespace jump {
namespace {

// Layout key: bit 0 desk present, bits 1-3 number of ground obstacles, bits 4-6 number of aerial ones.
int layoutKey(bool desk, int ground, int aerial) { return (desk ? 1 : 0) | (ground << 1) | (aerial << 4); }

constexpr double kNoObstacle = 0.0;

// Raw SI difference below which two features are the same value (library files store 17 digits).
constexpr double kSameValue = 1e-9;

bool validOptions(const SelectorOptions& o) {
  const bool scales = o.distance_scale_m > 0 && o.rotation_scale_rad > 0 && o.height_scale_m > 0 &&
                      o.position_scale_m > 0;
  const bool accuracy = o.accuracy_distance_m >= 0 && o.accuracy_rotation_rad >= 0 && o.accuracy_height_m >= 0 &&
                        o.accuracy_position_m >= 0;
  return o.tolerance >= 0 && scales && accuracy && o.min_success_rate >= 0 && o.min_success_rate <= 1;
}

// Per feature: the selector's scale or accuracy kind (features as in taskFeatures()).
std::array<double, kNumTaskFeatures> perFeature(double distance, double rotation, double height, double position) {
  return {distance, rotation, height, position, height, position, position, height, position, position};
}

struct Match {
  bool same = true;     // every feature equal: the library holds the task itself
  bool in_band = true;  // every feature within its accuracy
};
Match matchOf(const std::array<double, kNumTaskFeatures>& entry, const std::array<double, kNumTaskFeatures>& task,
              const std::array<double, kNumTaskFeatures>& accuracy) {
  Match m;
  for (int i = 0; i < kNumTaskFeatures; ++i) {
    const double diff = std::abs(entry[i] - task[i]);
    m.same = m.same && diff <= kSameValue;
    m.in_band = m.in_band && diff <= accuracy[i];
  }
  return m;
}

}  // namespace

TaskFeatures taskFeatures(const JumpTask& task) {
  TaskFeatures f;
  const bool desk = task.landing_height > 0;
  f.value[0] = task.distance;
  f.value[1] = task.rotation;
  f.value[2] = task.landing_height;
  f.value[3] = desk ? task.landing_surface_start : 0.0;
  int ground = 0, aerial = 0;
  int tallest = -1, lowest = -1;
  for (int i = 0; i < task.num_obstacles && i < kMaxObstacles; ++i) {
    const Obstacle& o = task.obstacles[i];
    if (o.kind == Obstacle::Kind::kGround) {
      ++ground;
      if (tallest < 0 || o.height > task.obstacles[tallest].height) tallest = i;
    } else {
      ++aerial;
      if (lowest < 0 || o.height < task.obstacles[lowest].height) lowest = i;
    }
  }
  f.value[4] = f.value[5] = f.value[6] = kNoObstacle;
  f.value[7] = f.value[8] = f.value[9] = kNoObstacle;
  if (tallest >= 0) {
    const Obstacle& o = task.obstacles[tallest];
    f.value[4] = o.height;
    f.value[5] = o.start;
    f.value[6] = o.end;
  }
  if (lowest >= 0) {
    const Obstacle& o = task.obstacles[lowest];
    f.value[7] = o.height;
    f.value[8] = o.start;
    f.value[9] = o.end;
  }
  f.layout = layoutKey(desk, ground, aerial);
  return f;
}

TrajectoryLibrary TrajectoryLibrary::load(const std::string& dir, IndexLoadReport* report) {
  return loadChecked(dir, nullptr, report);
}

TrajectoryLibrary TrajectoryLibrary::load(const std::string& dir, const RobotModel& model, IndexLoadReport* report) {
  return loadChecked(dir, &model, report);
}

TrajectoryLibrary TrajectoryLibrary::loadChecked(const std::string& dir, const RobotModel* model,
                                                 IndexLoadReport* report) {
  IndexLoadReport local;
  IndexLoadReport* rep = report ? report : &local;
  // The index's own checks (fields, family, duplicate id, invalid task); file checks follow per entry.
  LibraryIndex index = readLibraryIndex(dir + "/index.yaml", rep);
  std::vector<LibraryEntry> entries;
  std::vector<Trajectory> trajectories;
  entries.reserve(index.entries.size());
  trajectories.reserve(index.entries.size());
  std::map<std::string, std::string> file_owner;  // file -> the entry that plays it
  for (LibraryEntry& e : index.entries) {
    if (!e.feasible) continue;  // a record of a failed task, not a trajectory
    try {
      // One trajectory per entry: a hand-edited or swapped index naming one file twice would play one entry's
      // motion for another's task.
      const auto owner = file_owner.emplace(e.file, e.id);
      if (!owner.second) throw std::runtime_error("file '" + e.file + "' is already entry '" + owner.first->second + "''s");
      Trajectory t = readTrajectory(dir + "/" + e.file);  // verifies the CRC, header and layout
      std::string why;
      if (model && !checkTrajectoryPlausible(t, *model, &why))
        throw std::runtime_error(dir + "/" + e.file + ": " + why);
      entries.push_back(std::move(e));
      trajectories.push_back(std::move(t));
    } catch (const std::exception& ex) {
      rep->errors.push_back("entry '" + e.id + "': " + ex.what());
    }
  }
  return fromEntries(std::move(entries), std::move(trajectories));
}

TrajectoryLibrary TrajectoryLibrary::fromEntries(std::vector<LibraryEntry> entries,
                                                 std::vector<Trajectory> trajectories) {
  if (entries.size() != trajectories.size())
    throw std::invalid_argument("TrajectoryLibrary::fromEntries: " + std::to_string(entries.size()) +
                                " entries but " + std::to_string(trajectories.size()) + " trajectories");
  if (entries.size() > static_cast<size_t>(std::numeric_limits<int>::max()))
    throw std::invalid_argument("TrajectoryLibrary::fromEntries: too many entries");
  TrajectoryLibrary lib;
  lib.entries_ = std::move(entries);
  lib.trajectories_ = std::move(trajectories);
  lib.buildFeatures();
  return lib;
}

void TrajectoryLibrary::buildFeatures() {
  features_.clear();
  features_.reserve(entries_.size());
  for (size_t i = 0; i < entries_.size(); ++i) {
    const LibraryEntry& e = entries_[i];
    const int fam = static_cast<int>(e.task.family);
    if (!e.feasible || fam < 0 || fam >= kNumFamilies || trajectories_[i].frames.empty()) continue;
    FeatureRow row;
    row.entry = static_cast<int>(i);
    const TaskFeatures tf = taskFeatures(e.task);
    row.layout = tf.layout;
    row.features = tf.value;
    row.energy = e.optimal_energy_cost;
    row.certification = !e.has_certification        ? Certification::kUnknown
                        : e.certification.certified ? Certification::kCertified
                                                    : Certification::kFailed;
    row.success_rate = e.has_certification ? e.certification.success_rate : 0.0;
    features_.push_back(row);
  }
  // Group by family, then obstacle layout (id order inside for a deterministic start).
  auto familyOf = [this](const FeatureRow& r) { return static_cast<int>(entries_[r.entry].task.family); };
  std::stable_sort(features_.begin(), features_.end(), [&](const FeatureRow& a, const FeatureRow& b) {
    if (familyOf(a) != familyOf(b)) return familyOf(a) < familyOf(b);
    if (a.layout != b.layout) return a.layout < b.layout;
    return entries_[a.entry].id < entries_[b.entry].id;
  });
  buckets_.clear();
  family_begin_.fill(0);
  for (int r = 0; r < static_cast<int>(features_.size()); ++r) {
    const int fam = familyOf(features_[r]);
    if (r == 0 || fam != familyOf(features_[r - 1]) || features_[r].layout != features_[r - 1].layout) {
      buckets_.push_back(LayoutBucket{features_[r].layout, 0, r, r});
      ++family_begin_[fam + 1];
    }
    buckets_.back().end = r + 1;
  }
  for (int f = 0; f < kNumFamilies; ++f) family_begin_[f + 1] += family_begin_[f];
  // Sort each bucket by its most spread feature (in default-scale units; any scale stays correct).
  const SelectorOptions defaults;
  const std::array<double, kNumTaskFeatures> scale = perFeature(defaults.distance_scale_m, defaults.rotation_scale_rad,
                                                                defaults.height_scale_m, defaults.position_scale_m);
  for (LayoutBucket& b : buckets_) {
    double widest = -1;
    for (int k = 0; k < kNumTaskFeatures; ++k) {
      double lo = std::numeric_limits<double>::infinity(), hi = -lo;
      for (int r = b.begin; r < b.end; ++r) {
        lo = std::min(lo, features_[r].features[k]);
        hi = std::max(hi, features_[r].features[k]);
      }
      if ((hi - lo) / scale[k] > widest) {
        widest = (hi - lo) / scale[k];
        b.sort_feature = k;
      }
    }
    for (int r = b.begin; r < b.end; ++r)
      b.has_certified = b.has_certified || features_[r].certification == Certification::kCertified;
    const int k = b.sort_feature;
    std::stable_sort(features_.begin() + b.begin, features_.begin() + b.end,
                     [k](const FeatureRow& x, const FeatureRow& y) { return x.features[k] < y.features[k]; });
  }
}

namespace {

std::array<double, kNumTaskFeatures> inverseScales(const SelectorOptions& o) {
  return perFeature(1.0 / o.distance_scale_m, 1.0 / o.rotation_scale_rad, 1.0 / o.height_scale_m,
                    1.0 / o.position_scale_m);
}

// Per feature, how far an entry may lie from the task and still count as accurate (kSameValue included).
std::array<double, kNumTaskFeatures> accuracyBand(const SelectorOptions& o) {
  std::array<double, kNumTaskFeatures> accuracy =
      perFeature(o.accuracy_distance_m, o.accuracy_rotation_rad, o.accuracy_height_m, o.accuracy_position_m);
  for (double& a : accuracy) a += kSameValue;
  return accuracy;
}

// Why no entry was selected, the first reason that applies.
const char* refusalReason(bool any_within, bool any_clears, bool certified_below_rate, bool only_uncertified) {
  if (!any_within) return "too far: nearest entry beyond tolerance";
  if (!any_clears) return "no entry within tolerance clears the task's obstacles";
  if (certified_below_rate) return "no certified entry within tolerance reaches min_success_rate";
  if (only_uncertified) return "no certified entry within tolerance";
  return "every entry within tolerance failed certification";
}

}  // namespace

const char* selectionRuleName(SelectionRule rule) {
  switch (rule) {
    case SelectionRule::kExact: return "exact";
    case SelectionRule::kWithinAccuracy: return "within_accuracy";
    case SelectionRule::kNearest: return "nearest";
    default: return "none";
  }
}

// One certification class's candidates: the exact match, the least energy within the accuracy band and the
// nearest, all within tolerance and clearing the obstacles.
struct TrajectoryLibrary::Candidates {
  struct Pick {
    const FeatureRow* row = nullptr;
    double d2 = 0;
  };
  Pick exact, band, nearest;
  bool any() const { return nearest.row != nullptr; }
  // Ties go to the smaller distance, then the lower entry index, so the choice is deterministic.
  void offer(const FeatureRow& r, double d2, bool same, bool in_band) {
    if (same && (!exact.row || cheaper(r, d2, exact))) exact = {&r, d2};
    if (in_band && (!band.row || cheaper(r, d2, band))) band = {&r, d2};
    if (!nearest.row || d2 < nearest.d2 || (d2 == nearest.d2 && cheaper(r, d2, nearest))) nearest = {&r, d2};
  }
  static bool cheaper(const FeatureRow& r, double d2, const Pick& p) {
    if (r.energy != p.row->energy) return r.energy < p.row->energy;
    return d2 < p.d2 || (d2 == p.d2 && r.entry < p.row->entry);
  }
};

const TrajectoryLibrary::LayoutBucket* TrajectoryLibrary::bucketFor(const JumpTask& task, const SelectorOptions& options,
                                                                    TaskFeatures* tf, const char** reason) const {
  const int fam = static_cast<int>(task.family);
  if (fam < 0 || fam >= kNumFamilies) {
    *reason = "unknown family";
    return nullptr;
  }
  const int begin = family_begin_[fam], end = family_begin_[fam + 1];
  if (begin == end) {
    *reason = "no entry for family";
    return nullptr;
  }
  if (!validOptions(options)) {
    *reason = "invalid selector options (tolerance < 0, a scale <= 0, an accuracy < 0 or min_success_rate "
              "outside [0, 1])";
    return nullptr;
  }
  *tf = taskFeatures(task);
  const LayoutBucket* bucket = nullptr;
  for (int b = begin; b < end; ++b)
    if (buckets_[b].layout == tf->layout) bucket = &buckets_[b];
  if (!bucket) *reason = "no entry with this obstacle layout (desk, ground and aerial obstacle counts)";
  return bucket;
}

Selection TrajectoryLibrary::select(const JumpTask& task, const SelectorOptions& options) const {
  Selection out;
  TaskFeatures tf;
  const LayoutBucket* bucket = bucketFor(task, options, &tf, &out.reason);
  if (!bucket) return out;
  const std::array<double, kNumTaskFeatures> inv_scale = inverseScales(options), accuracy = accuracyBand(options);
  const double slack = options.obstacle_height_slack_m + 1e-9;

  // Sweep outwards from the task's value of the bucket's sort feature, always taking the side with the
  // smaller gap; that gap alone bounds the distance from below. The sweep stops once the gap exceeds the
  // tolerance (and the nearest distance, for the refusal), or earlier once the top class holds an answer no
  // further row can beat: an exact match, a row within the band (only band rows could be cheaper),
  // or a nearest closer than the band's edge on the sort feature.
  Candidates cls[3];  // indexed by Certification
  const Candidates& certified = cls[static_cast<int>(Certification::kCertified)];
  const Candidates& unknown = cls[static_cast<int>(Certification::kUnknown)];
  // The class the answer comes from whenever it holds a candidate: uncertified rows only count when the bucket
  // has no certified row and certificates are not required.
  const Candidates& top = bucket->has_certified || options.require_certified ? certified : unknown;
  const double tol2 = options.tolerance * options.tolerance;
  double nearest2 = std::numeric_limits<double>::infinity();
  bool any_within = false, any_clears = false, any_below_rate = false;
  const int k = bucket->sort_feature;
  const double qk = tf.value[k], sk = inv_scale[k];
  const double band_k2 = (accuracy[k] * sk) * (accuracy[k] * sk), same_k2 = (kSameValue * sk) * (kSameValue * sk);
  const FeatureRow* first = features_.data() + bucket->begin;
  const FeatureRow* last = features_.data() + bucket->end;
  const FeatureRow* hi = std::lower_bound(first, last, qk, [k](const FeatureRow& r, double v) { return r.features[k] < v; });
  const FeatureRow* lo = hi;  // rows [first, lo) and [hi, last) remain
  for (;;) {
    const double gap_lo = lo > first ? (qk - (lo - 1)->features[k]) * sk : std::numeric_limits<double>::infinity();
    const double gap_hi = hi < last ? (hi->features[k] - qk) * sk : std::numeric_limits<double>::infinity();
    const double bound = std::max(tol2, nearest2);  // rows beyond it matter to nothing
    double stop = bound;
    if (top.exact.row) stop = std::min(stop, same_k2);
    else if (top.band.row) stop = std::min(stop, band_k2);
    else if (top.any()) stop = std::min(stop, std::max(band_k2, top.nearest.d2));
    // Both sides exhausted ends the sweep even when `stop` is infinite (no row had a finite distance: a task
    // value so large that every difference overflows, or an infinite tolerance); a side that is exhausted is
    // never taken, whatever the gaps (found by fuzz_library_load: ASan, a read past the bucket's last row).
    if (lo == first && hi == last) break;
    const bool take_lo = hi == last || (lo > first && gap_lo < gap_hi);
    const double gap = take_lo ? gap_lo : gap_hi;
    if (!(gap * gap <= stop)) break;
    const FeatureRow& row = take_lo ? *--lo : *hi++;
    double d2 = 0;
    for (int i = 0; i < kNumTaskFeatures && d2 <= bound; ++i) {
      const double d = (row.features[i] - tf.value[i]) * inv_scale[i];
      d2 += d * d;
    }
    if (d2 < nearest2) nearest2 = d2;
    if (!(d2 <= tol2)) continue;
    any_within = true;
    if (options.conservative_obstacles) {
      // Ground obstacle at least as tall as the task's; aerial lower edge at least as low as the task's.
      const bool ground_ok = row.features[4] >= tf.value[4] - slack;
      const bool aerial_ok = row.features[7] <= tf.value[7] + slack;
      if (!ground_ok || !aerial_ok) continue;
    }
    any_clears = true;
    int c = static_cast<int>(row.certification);
    // A certificate whose randomized rollouts land too rarely counts as failed where certificates are required.
    if (row.certification == Certification::kCertified && options.require_certified &&
        row.success_rate < options.min_success_rate) {
      c = static_cast<int>(Certification::kFailed);
      any_below_rate = true;
    }
    const Match m = matchOf(row.features, tf.value, accuracy);
    cls[c].offer(row, d2, m.same, m.in_band);
  }
  const Candidates* chosen = certified.any() ? &certified : nullptr;
  if (!chosen && !options.require_certified && unknown.any()) chosen = &unknown;
  if (chosen) return choose(*chosen);
  out.distance = std::sqrt(nearest2);
  out.reason = refusalReason(any_within, any_clears, options.require_certified && any_below_rate,
                             options.require_certified && unknown.any());
  return out;
}

// The landing first: an exact match, else the least energy within the accuracy band, else the nearest.
Selection TrajectoryLibrary::choose(const Candidates& c) const {
  Selection out;
  const Candidates::Pick* pick = &c.nearest;
  out.rule = SelectionRule::kNearest;
  if (c.exact.row) {
    pick = &c.exact;
    out.rule = SelectionRule::kExact;
  } else if (c.band.row) {
    pick = &c.band;
    out.rule = SelectionRule::kWithinAccuracy;
  }
  out.ok = true;
  out.entry = &entries_[pick->row->entry];
  out.trajectory = &trajectories_[pick->row->entry];
  out.distance = std::sqrt(pick->d2);
  return out;
}

}  // namespace jump
