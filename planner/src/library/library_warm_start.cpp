// Warm start of the optimiser from a library: the designs of the entries nearest the task.
#include <algorithm>
#include <cmath>

#include "jump/trajectory_library.h"
#include "jump_planner/plan.h"

namespace jump::planner {
namespace {

// Normalised feature distance of two tasks of one layout, with the selector's default scales.
double featureDistance(const TaskFeatures& a, const TaskFeatures& b) {
  const SelectorOptions scales;
  double d2 = 0;
  for (int i = 0; i < kNumTaskFeatures; ++i) {
    const double scale = i == 0                          ? scales.distance_scale_m
                         : i == 1                        ? scales.rotation_scale_rad
                         : (i == 2 || i == 4 || i == 7) ? scales.height_scale_m
                                                          : scales.position_scale_m;
    const double e = (a.value[i] - b.value[i]) / scale;
    d2 += e * e;
  }
  return std::sqrt(d2);
}

}  // namespace

std::vector<std::vector<double>> warmStartDesigns(const LibraryIndex& index, const JumpTask& task, int dimension,
                                                  int count) {
  const TaskFeatures want = taskFeatures(task);
  struct Candidate {
    double distance;
    const LibraryEntry* entry;
  };
  std::vector<Candidate> near;
  for (const LibraryEntry& e : index.entries) {
    if (!e.feasible || e.task.family != task.family) continue;
    if (e.optimal_design.size() != static_cast<size_t>(dimension)) continue;
    const TaskFeatures f = taskFeatures(e.task);
    if (f.layout != want.layout) continue;
    near.push_back({featureDistance(want, f), &e});
  }
  std::sort(near.begin(), near.end(), [](const Candidate& a, const Candidate& b) {
    return a.distance != b.distance ? a.distance < b.distance : a.entry->id < b.entry->id;
  });
  std::vector<std::vector<double>> designs;
  // A task between its two nearest entries: their designs interpolated by distance come first (the designs
  // vary smoothly along a family: the phase times, boundary states and force shapes of a 0.36 m jump lie
  // between those of 0.3 and 0.425 m).
  if (count >= 2 && near.size() >= 2 && near[0].distance > 0) {
    const double d0 = near[0].distance, d1 = near[1].distance;
    std::vector<double> mix(dimension);
    for (int j = 0; j < dimension; ++j)
      mix[j] = (d1 * near[0].entry->optimal_design[j] + d0 * near[1].entry->optimal_design[j]) / (d0 + d1);
    designs.push_back(std::move(mix));
  }
  for (size_t i = 0; i < near.size() && static_cast<int>(designs.size()) < count; ++i)
    designs.push_back(near[i].entry->optimal_design);
  return designs;
}

}  // namespace jump::planner
