#pragma once
// The pre-motion library in memory: index + every trajectory, loaded and checksum-verified once at start-up.
// Selecting (paper III-E) is nearest neighbour on normalised task features within the family; among the
// entries within tolerance the least energy wins; certified entries are preferred. select() does no file
// I/O and no heap allocation, so the controller may call it from its loop.
#include <string>
#include <vector>

#include "jump/library_index.h"
#include "jump/trajectory.h"

namespace jump {

struct SelectorOptions {
  double tolerance = 1.0;          // max normalised feature distance accepted
  bool require_certified = false;  // refuse entries the simulator has not certified
};

struct Selection {
  bool ok = false;
  const LibraryEntry* entry = nullptr;       // valid while the library lives
  const Trajectory* trajectory = nullptr;
  double distance = 0;                       // normalised feature distance of the choice (or of the nearest)
  const char* reason = "";                   // static string when !ok: "no entry for family", "too far", ...
};

class TrajectoryLibrary {
 public:
  // Loads <dir>/index.yaml and every feasible entry's trajectory file. Bad entries (corrupt file, missing
  // file, duplicate id, unknown family) are reported and skipped; the rest stay usable. Throws ConfigError
  // when the index itself is unreadable.
  static TrajectoryLibrary load(const std::string& dir, IndexLoadReport* report);
  // Builds from entries already in memory (tests, benchmarks).
  static TrajectoryLibrary fromEntries(std::vector<LibraryEntry> entries, std::vector<Trajectory> trajectories);

  Selection select(const JumpTask& task, const SelectorOptions& options) const;
  size_t size() const { return entries_.size(); }
  const std::vector<LibraryEntry>& entries() const { return entries_; }

 private:
  std::vector<LibraryEntry> entries_;
  std::vector<Trajectory> trajectories_;
  // Implementation detail (feature vectors, per-family buckets) is the implementer's choice.
  struct FeatureRow {
    int family = 0;
    double features[8] = {};
  };
  std::vector<FeatureRow> features_;
  void buildFeatures();
};

}  // namespace jump
