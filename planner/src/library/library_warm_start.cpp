// Warm start of the optimiser from a library: the designs of the entries nearest the task.
#include <algorithm>
#include <cmath>

#include "jump/trajectory_library.h"
#include "jump_planner/plan.h"

namespace jump::planner {
namespace {

// Feature i of a task in the selector's default scale.
double scaledFeature(const TaskFeatures& f, int i) {
  const SelectorOptions scales;
  const double scale = i == 0                          ? scales.distance_scale_m
                       : i == 1                        ? scales.rotation_scale_rad
                       : (i == 2 || i == 4 || i == 7) ? scales.height_scale_m
                                                        : scales.position_scale_m;
  return f.value[i] / scale;
}

// Normalised feature distance of two tasks of one layout, with the selector's default scales.
double featureDistance(const TaskFeatures& a, const TaskFeatures& b) {
  double d2 = 0;
  for (int i = 0; i < kNumTaskFeatures; ++i) {
    const double e = scaledFeature(a, i) - scaledFeature(b, i);
    d2 += e * e;
  }
  return std::sqrt(d2);
}

// Where `want` projects onto the line from `a` (0) to `b` (1) in normalised features, within
// [-kMaxExtrapolation, 1 + kMaxExtrapolation]; NaN when a and b coincide.
constexpr double kMaxExtrapolation = 0.5;
double lineParameter(const TaskFeatures& want, const TaskFeatures& a, const TaskFeatures& b) {
  double along = 0, length2 = 0;
  for (int i = 0; i < kNumTaskFeatures; ++i) {
    const double ab = scaledFeature(b, i) - scaledFeature(a, i);
    along += (scaledFeature(want, i) - scaledFeature(a, i)) * ab;
    length2 += ab * ab;
  }
  if (!(length2 > 0)) return std::nan("");
  return std::clamp(along / length2, -kMaxExtrapolation, 1.0 + kMaxExtrapolation);
}

}  // namespace

std::vector<std::vector<double>> warmStartDesigns(const LibraryIndex& index, const JumpTask& task, int dimension,
                                                  int count) {
  const TaskFeatures want = taskFeatures(task);
  struct Candidate {
    double distance;
    const LibraryEntry* entry;
    TaskFeatures features;
  };
  std::vector<Candidate> near;
  for (const LibraryEntry& e : index.entries) {
    if (!e.feasible || e.task.family != task.family) continue;
    if (e.optimal_design.size() != static_cast<size_t>(dimension)) continue;
    const TaskFeatures f = taskFeatures(e.task);
    if (f.layout != want.layout) continue;
    near.push_back({featureDistance(want, f), &e, f});
  }
  std::sort(near.begin(), near.end(), [](const Candidate& a, const Candidate& b) {
    return a.distance != b.distance ? a.distance < b.distance : a.entry->id < b.entry->id;
  });
  std::vector<std::vector<double>> designs;
  // A task the library does not hold: the designs of its two nearest entries interpolated (or extrapolated, up
  // to half their spacing beyond either) at the task's place on the line between them come first (the designs
  // vary smoothly along a family: the phase times, boundary states and force shapes of a 0.36 m jump lie
  // between those of 0.3 and 0.425 m).
  const double t = near.size() >= 2 ? lineParameter(want, near[0].features, near[1].features) : std::nan("");
  if (std::isfinite(t) && count >= 2 && near[0].distance > 0) {
    const std::vector<double>& a = near[0].entry->optimal_design;
    const std::vector<double>& b = near[1].entry->optimal_design;
    std::vector<double> mix(dimension);
    for (int j = 0; j < dimension; ++j) mix[j] = a[j] + t * (b[j] - a[j]);
    designs.push_back(std::move(mix));
  }
  for (size_t i = 0; i < near.size() && static_cast<int>(designs.size()) < count; ++i)
    designs.push_back(near[i].entry->optimal_design);
  return designs;
}

}  // namespace jump::planner
