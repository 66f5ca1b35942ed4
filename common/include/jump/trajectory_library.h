#pragma once
// The pre-motion library in memory: index + every trajectory, loaded and checksum-verified once at start-up.
// Selecting (paper III-E) puts the requested landing first: within the family and obstacle layout, an entry
// planned for exactly the task wins; else the least energy among entries matching the task within a set
// accuracy; else the nearest entry on normalised task features, up to a tolerance; certified entries are
// preferred. select() does no file I/O and no heap allocation, so the controller may call it from its loop.
// Features, normalisation, the rule and the refusal reasons are documented in docs/library.md.
#include <array>
#include <string>
#include <vector>

#include "jump/library_index.h"
#include "jump/robot_model.h"
#include "jump/trajectory.h"

namespace jump {

struct SelectorOptions {
  double tolerance = 1.0;          // max normalised feature distance accepted
  // Accuracy band: an entry whose every feature is this close to the task's counts as the requested jump, and
  // among those the least energy wins; outside it the nearest entry wins (energy never buys landing error).
  double accuracy_distance_m = 0.02;                    // landing distance along the family's axis
  double accuracy_rotation_rad = 0.034906585039886591;  // 2 deg, rotation about the axis
  double accuracy_height_m = 0.01;                      // landing height, obstacle heights
  double accuracy_position_m = 0.02;                    // obstacle extents and the desk edge along the axis
  bool require_certified = false;  // refuse entries the simulator has not certified
  // With require_certified: refuse certified entries whose certification success_rate (randomized rollouts,
  // library_index.h) is below this. In [0, 1]; 0 = the nominal certificate alone decides.
  double min_success_rate = 0.0;
  // Normalisation: a feature difference of one scale counts as distance 1 (docs/library.md).
  double distance_scale_m = 0.10;    // landing distance along the family's axis
  double rotation_scale_rad = 0.50;  // rotation about the family's axis
  double height_scale_m = 0.05;      // landing height, obstacle heights
  double position_scale_m = 0.10;    // obstacle extents and the desk edge along the axis
  // Conservative obstacles: an entry is only chosen when its ground obstacle is at least as tall and its
  // aerial obstacle's lower edge at least as low as the task's (less this slack), so the planned swing clears
  // the real obstacle.
  bool conservative_obstacles = true;
  double obstacle_height_slack_m = 0.0;
};

// Which rule chose the entry (kNone when refused).
enum class SelectionRule : int { kNone = 0, kExact, kWithinAccuracy, kNearest };
const char* selectionRuleName(SelectionRule rule);  // "none", "exact", "within_accuracy", "nearest"

struct Selection {
  bool ok = false;
  SelectionRule rule = SelectionRule::kNone;
  const LibraryEntry* entry = nullptr;       // valid while the library lives
  const Trajectory* trajectory = nullptr;
  double distance = 0;                       // normalised feature distance of the choice (or of the nearest)
  const char* reason = "";                   // static string when !ok: "no entry for family", "too far", ...
};

// Selector features of a task, raw SI values (normalised at select time by SelectorOptions' scales):
//   0 distance, 1 rotation, 2 landing height, 3 desk edge (0 without a desk), 4 tallest ground obstacle
//   height, 5-6 its start/end, 7 lowest aerial obstacle's lower edge, 8-9 its start/end (zeros when absent).
// `layout` = obstacle layout key (desk present, number of ground and aerial obstacles): entries are only
// compared with tasks of the same family and layout.
constexpr int kNumTaskFeatures = 10;
struct TaskFeatures {
  int layout = 0;
  std::array<double, kNumTaskFeatures> value{};
};
TaskFeatures taskFeatures(const JumpTask& task);

class TrajectoryLibrary {
 public:
  // Loads <dir>/index.yaml and every feasible entry's trajectory file. Bad entries (corrupt file, missing
  // file, duplicate id, unknown family) are reported and skipped; the rest stay usable. Infeasible entries
  // are skipped silently (they are a record of the build, not a trajectory). Throws ConfigError when the
  // index itself is unreadable.
  static TrajectoryLibrary load(const std::string& dir, IndexLoadReport* report);
  // The same, and every trajectory must also be plausible for `model` (checkTrajectoryPlausible: joint
  // angles, speeds, torques, foot forces and body state within the robot's limits with margins); an
  // implausible entry is reported and skipped like a corrupt one. The controller and the simulator load so.
  static TrajectoryLibrary load(const std::string& dir, const RobotModel& model, IndexLoadReport* report);
  // Builds from entries already in memory (tests, benchmarks); trajectories[i] belongs to entries[i].
  // Throws std::invalid_argument when the sizes differ. Infeasible entries are kept but never selected.
  static TrajectoryLibrary fromEntries(std::vector<LibraryEntry> entries, std::vector<Trajectory> trajectories);

  Selection select(const JumpTask& task, const SelectorOptions& options) const;
  size_t size() const { return entries_.size(); }
  const std::vector<LibraryEntry>& entries() const { return entries_; }

  // An empty library (every select() refuses with "no entry for family"). Copies and moves are allowed;
  // a Selection's pointers refer into the library it came from.

 private:
  enum class Certification : int { kUnknown = 0, kCertified = 1, kFailed = 2 };
  // One selectable (feasible) entry, grouped by family and sorted by energy within it.
  struct FeatureRow {
    int entry = 0;  // index into entries_ / trajectories_
    int layout = 0;
    Certification certification = Certification::kUnknown;
    double success_rate = 0;  // certification.success_rate (0 without a certificate)
    double energy = 0;
    std::array<double, kNumTaskFeatures> features{};
  };
  std::vector<LibraryEntry> entries_;
  std::vector<Trajectory> trajectories_;
  // Rows grouped by (family, layout); one bucket per pair present. Within a bucket the rows are sorted by
  // one feature (the one that spreads most, in default-scale units) so select() sweeps outwards from the
  // task's value and stops once that feature alone puts every further row out of reach.
  struct LayoutBucket {
    int layout = 0;
    int sort_feature = 0;
    int begin = 0, end = 0;  // rows [begin, end) of features_
    bool has_certified = false;
  };
  std::vector<FeatureRow> features_;
  std::vector<LayoutBucket> buckets_;
  std::array<int, kNumFamilies + 1> family_begin_{};  // buckets of family f: [family_begin_[f], family_begin_[f+1])
  void buildFeatures();
  static TrajectoryLibrary loadChecked(const std::string& dir, const RobotModel* model, IndexLoadReport* report);
  // The bucket select() sweeps for `task` (its features into `tf`), or null with the refusal in `reason`.
  const LayoutBucket* bucketFor(const JumpTask& task, const SelectorOptions& options, TaskFeatures* tf,
                                const char** reason) const;
  struct Candidates;
  Selection choose(const Candidates& c) const;
};

}  // namespace jump
