#include "jump/trajectory_library.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace jump {
namespace {

// Layout key: bit 0 desk present, bits 1-3 number of ground obstacles, bits 4-6 number of aerial ones.
int layoutKey(bool desk, int ground, int aerial) { return (desk ? 1 : 0) | (ground << 1) | (aerial << 4); }

// Feature distance in normalised units (Euclidean over the scaled differences).
double normalisedDistance(const std::array<double, kNumTaskFeatures>& a, const std::array<double, kNumTaskFeatures>& b,
                          const std::array<double, kNumTaskFeatures>& inv_scale) {
  double s = 0;
  for (int i = 0; i < kNumTaskFeatures; ++i) {
    const double d = (a[i] - b[i]) * inv_scale[i];
    s += d * d;
  }
  return std::sqrt(s);
}

constexpr double kNoObstacle = 0.0;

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
  IndexLoadReport local;
  IndexLoadReport* rep = report ? report : &local;
  // The index's own checks (fields, family, duplicate id, invalid task); file checks follow per entry.
  LibraryIndex index = readLibraryIndex(dir + "/index.yaml", rep);
  std::vector<LibraryEntry> entries;
  std::vector<Trajectory> trajectories;
  entries.reserve(index.entries.size());
  trajectories.reserve(index.entries.size());
  for (LibraryEntry& e : index.entries) {
    if (!e.feasible) continue;  // a record of a failed task, not a trajectory
    try {
      Trajectory t = readTrajectory(dir + "/" + e.file);  // verifies the CRC, header and layout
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
    features_.push_back(row);
  }
  // Group by family; within a family by energy (then id) so the first hit is the cheapest.
  std::stable_sort(features_.begin(), features_.end(), [this](const FeatureRow& a, const FeatureRow& b) {
    const int fa = static_cast<int>(entries_[a.entry].task.family), fb = static_cast<int>(entries_[b.entry].task.family);
    if (fa != fb) return fa < fb;
    if (a.energy != b.energy) return a.energy < b.energy;
    return entries_[a.entry].id < entries_[b.entry].id;
  });
  family_begin_.fill(0);
  for (const FeatureRow& r : features_) ++family_begin_[static_cast<int>(entries_[r.entry].task.family) + 1];
  for (int f = 0; f < kNumFamilies; ++f) family_begin_[f + 1] += family_begin_[f];
}

Selection TrajectoryLibrary::select(const JumpTask& task, const SelectorOptions& options) const {
  Selection out;
  const int fam = static_cast<int>(task.family);
  if (fam < 0 || fam >= kNumFamilies) {
    out.reason = "unknown family";
    return out;
  }
  const int begin = family_begin_[fam], end = family_begin_[fam + 1];
  if (begin == end) {
    out.reason = "no entry for family";
    return out;
  }
  if (!(options.tolerance >= 0) || !(options.distance_scale_m > 0) || !(options.rotation_scale_rad > 0) ||
      !(options.height_scale_m > 0) || !(options.position_scale_m > 0)) {
    out.reason = "invalid selector options (tolerance < 0 or a scale <= 0)";
    return out;
  }
  const TaskFeatures tf = taskFeatures(task);
  const double ih = 1.0 / options.height_scale_m, ip = 1.0 / options.position_scale_m;
  const std::array<double, kNumTaskFeatures> inv_scale = {
      1.0 / options.distance_scale_m, 1.0 / options.rotation_scale_rad, ih, ip, ih, ip, ip, ih, ip, ip};
  const double slack = options.obstacle_height_slack_m + 1e-9;

  // One pass: nearest of the same layout (for the refusal), and the least-energy entry within tolerance in
  // each certification class. Rows are energy-sorted, so the first admissible row of a class is its best;
  // ties in energy are broken by the smaller distance.
  const FeatureRow* best[3] = {nullptr, nullptr, nullptr};  // indexed by Certification
  double best_distance[3] = {0, 0, 0};
  double nearest = std::numeric_limits<double>::infinity();
  bool any_layout = false, any_within = false, any_clears = false;
  for (int r = begin; r < end; ++r) {
    const FeatureRow& row = features_[r];
    if (row.layout != tf.layout) continue;
    any_layout = true;
    const double d = normalisedDistance(row.features, tf.value, inv_scale);
    nearest = std::min(nearest, d);
    if (!(d <= options.tolerance)) continue;
    any_within = true;
    if (options.conservative_obstacles) {
      // Ground obstacle at least as tall as the task's; aerial lower edge at least as low as the task's.
      const bool ground_ok = row.features[4] >= tf.value[4] - slack;
      const bool aerial_ok = row.features[7] <= tf.value[7] + slack;
      if (!ground_ok || !aerial_ok) continue;
    }
    any_clears = true;
    const int c = static_cast<int>(row.certification);
    if (!best[c] || (row.energy == best[c]->energy && d < best_distance[c])) {
      best[c] = &row;
      best_distance[c] = d;
    }
  }
  const int kC = static_cast<int>(Certification::kCertified), kU = static_cast<int>(Certification::kUnknown);
  const FeatureRow* chosen = best[kC];
  double chosen_distance = best_distance[kC];
  if (!chosen && !options.require_certified) {
    chosen = best[kU];
    chosen_distance = best_distance[kU];
  }
  if (chosen) {
    out.ok = true;
    out.entry = &entries_[chosen->entry];
    out.trajectory = &trajectories_[chosen->entry];
    out.distance = chosen_distance;
    return out;
  }
  out.distance = any_layout ? nearest : 0.0;
  if (!any_layout) out.reason = "no entry with this obstacle layout (desk, ground and aerial obstacle counts)";
  else if (!any_within) out.reason = "too far: nearest entry beyond tolerance";
  else if (!any_clears) out.reason = "no entry within tolerance clears the task's obstacles";
  else if (options.require_certified && best[kU]) out.reason = "no certified entry within tolerance";
  else out.reason = "every entry within tolerance failed certification";
  return out;
}

}  // namespace jump
