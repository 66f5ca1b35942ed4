#include "jump_sim/certification.h"

#include <atomic>
#include <mutex>
#include <thread>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>

#include "jump/crc32.h"
#include "jump_sim/mujoco_plant.h"
#include "jump_sim/perturbation.h"
#include "jump_sim/refinement.h"

namespace jump::sim {

JumpMetrics runRollout(const RobotModel& robot, const SimConfig& config, const JumpTask& task,
                       const Trajectory& trajectory, const ControllerFactory& factory, const RunOptions& run,
                       const std::string& entry_id, uint64_t seed, int rollout) {
  const bool nominal = rollout < 0;
  const Perturbation p =
      nominal ? nominalPerturbation(config) : samplePerturbation(config.randomization, seed, entry_id, rollout);
  MujocoPlant plant(robot, nominal ? config : perturbedConfig(config, p), &task);
  if (!nominal) applyPerturbation(p, &plant);
  auto controller = factory(task, trajectory);
  RunOptions opt = run;
  opt.plan = &trajectory;
  return runClosedLoop(plant, *controller, task, opt);
}

CertificationRecord summarizeCertification(const JumpMetrics& nominal, const std::vector<JumpMetrics>& rollouts,
                                           uint64_t seed, bool refined, uint32_t judge_crc) {
  CertificationRecord c;
  c.certified = nominal.success;
  c.certified_tight = nominal.success_tight;
  c.landing_position_error_m = nominal.landing_position_error_m;
  c.landing_orientation_error_rad = nominal.landing_orientation_error_rad;
  c.non_foot_contacts = nominal.non_foot_contacts;
  c.stood_after = nominal.stood_after;
  c.peak_torque_nm = nominal.peak_torque_nm;
  c.refined = refined;
  c.judge_crc = judge_crc;
  if (rollouts.empty()) {
    setNominalOnlyRecord(&c);
    return c;
  }
  c.rollouts = static_cast<int>(rollouts.size());
  c.seed = seed;
  int pass = 0, pass_tight = 0;
  for (const JumpMetrics& m : rollouts) {
    pass += m.success ? 1 : 0;
    pass_tight += m.success_tight ? 1 : 0;
    c.worst_landing_position_error_m = std::max(c.worst_landing_position_error_m, m.landing_position_error_m);
    c.worst_landing_orientation_error_rad =
        std::max(c.worst_landing_orientation_error_rad, m.landing_orientation_error_rad);
  }
  c.success_rate = static_cast<double>(pass) / c.rollouts;
  c.success_rate_tight = static_cast<double>(pass_tight) / c.rollouts;
  return c;
}

CertificationRecord certifyEntry(const RobotModel& robot, const SimConfig& config, const LibraryEntry& entry,
                                 const Trajectory& trajectory, const ControllerFactory& factory,
                                 const RunOptions& run, int robust, uint64_t seed, uint32_t judge_crc,
                                 JumpMetrics* nominal_out) {
  const JumpMetrics nominal = runRollout(robot, config, entry.task, trajectory, factory, run, entry.id, seed, -1);
  std::vector<JumpMetrics> rollouts;
  for (int k = 0; k < robust; ++k)
    rollouts.push_back(runRollout(robot, config, entry.task, trajectory, factory, run, entry.id, seed, k));
  if (nominal_out) *nominal_out = nominal;
  return summarizeCertification(nominal, rollouts, seed, isRefinedFile(entry.file), judge_crc);
}

bool isRefinedFile(const std::string& file) {
  const std::string suffix = "_refined.traj";
  return file.size() > suffix.size() && file.compare(file.size() - suffix.size(), suffix.size(), suffix) == 0;
}

uint32_t judgeCrc(const SimConfig& config, const std::string& robot_config_path) {
  std::ifstream in(robot_config_path, std::ios::binary);
  if (!in) throw ConfigError("cannot read robot config " + robot_config_path + " for the judge CRC");
  const std::string robot((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const std::string sim = encodeSimConfig(config);
  const uint32_t crc = crc32(reinterpret_cast<const uint8_t*>(sim.data()), sim.size());
  return crc32(reinterpret_cast<const uint8_t*>(robot.data()), robot.size(), crc);
}

namespace {

// One run of the certification: entry `entry` (index into the library), rollout -1 (nominal) or k.
struct WorkItem {
  size_t entry = 0;
  int rollout = -1;
};

// Reads every due entry's trajectory and lists its runs: the nominal one and `robust` rollouts.
std::vector<WorkItem> planRuns(const std::string& dir, const LibraryIndex& index, const CertifyOptions& options,
                               std::vector<Trajectory>* trajectories, CertifySummary* summary) {
  std::vector<WorkItem> items;
  for (size_t i = 0; i < index.entries.size(); ++i) {
    const LibraryEntry& e = index.entries[i];
    CertifyResult& r = summary->results[i];
    r.id = e.id;
    r.family = familyName(e.task.family);
    if (!options.only.empty() && e.id.find(options.only) == std::string::npos) {
      r.skipped_reason = "not selected";
      continue;
    }
    if (!e.feasible) {
      r.skipped_reason = "infeasible plan";
      continue;
    }
    r.attempted = true;
    try {
      (*trajectories)[i] = readTrajectory(dir + "/" + e.file);
    } catch (const std::exception& ex) {
      r.skipped_reason = ex.what();
      summary->problems.push_back(e.id + ": " + ex.what());
      continue;
    }
    r.rollouts.resize(options.robust);
    for (int k = -1; k < options.robust; ++k) items.push_back(WorkItem{i, k});
  }
  return items;
}

// A nominal-only certificate from one run of the search (the plan that refinement could not make land).
void recordNominal(const JumpMetrics& m, uint32_t judge_crc, LibraryEntry* e) {
  e->has_certification = true;
  e->certification = summarizeCertification(m, {}, 0, isRefinedFile(e->file), judge_crc);
}

}  // namespace

CertifySummary certifyLibrary(const std::string& dir, const RobotModel& robot, const SimConfig& config,
                              const ControllerFactory& factory, const CertifyOptions& options) {
  CertifySummary summary;
  const std::string index_path = dir + "/index.yaml";
  IndexLoadReport report;
  LibraryIndex index = readLibraryIndex(index_path, &report, dir);  // throws ConfigError if unreadable
  summary.problems = report.errors;
  summary.entries = static_cast<int>(index.entries.size());
  summary.results.resize(index.entries.size());
  std::vector<Trajectory> trajectories(index.entries.size());
  const std::vector<WorkItem> items = planRuns(dir, index, options, &trajectories, &summary);
  // Runs of any entry in any order on any thread: each run's perturbation depends only on (seed, id, rollout).
  std::vector<std::string> errors(index.entries.size());
  std::atomic<size_t> next{0};
  std::mutex mutex;
  size_t finished = 0;
  auto worker = [&] {
    for (size_t w; (w = next++) < items.size();) {
      const WorkItem& item = items[w];
      const LibraryEntry& e = index.entries[item.entry];
      CertifyResult& r = summary.results[item.entry];
      bool success = false;
      std::string label = e.id + (item.rollout < 0 ? std::string(" nominal") : " rollout " + std::to_string(item.rollout));
      try {
        JumpMetrics m = runRollout(robot, config, e.task, trajectories[item.entry], factory, options.run, e.id,
                                   options.seed, item.rollout);
        success = m.success;
        label += success ? ": success" : ": failed (" + m.failure + ")";
        (item.rollout < 0 ? r.metrics : r.rollouts[item.rollout]) = std::move(m);
      } catch (const std::exception& ex) {
        std::lock_guard<std::mutex> lock(mutex);
        errors[item.entry] = std::string("run failed: ") + ex.what();
        label += std::string(": run failed: ") + ex.what();
      }
      if (options.progress) {
        std::lock_guard<std::mutex> lock(mutex);
        options.progress(++finished, items.size(), success, label);
      }
    }
  };
  const int jobs = std::max(1, options.jobs);
  std::vector<std::thread> threads;
  for (int j = 0; j < jobs; ++j) threads.emplace_back(worker);
  for (auto& t : threads) t.join();

  for (size_t i = 0; i < index.entries.size(); ++i) {
    CertifyResult& r = summary.results[i];
    LibraryEntry& e = index.entries[i];
    r.ran = r.attempted && r.skipped_reason.empty() && errors[i].empty();
    if (!errors[i].empty()) r.skipped_reason = errors[i];
    if (!r.ran) {
      // Its file does not read or a run threw: an old certificate must not outlive that.
      if (r.attempted) e.has_certification = false;
      continue;
    }
    ++summary.ran;
    if (r.metrics.success) ++summary.passed;
    r.record = summarizeCertification(r.metrics, r.rollouts, options.seed, isRefinedFile(e.file), options.judge_crc);
    e.has_certification = true;
    e.certification = r.record;
  }
  if (options.write_index && report.errors.empty() && summary.ran > 0) {
    writeLibraryIndex(index_path, index);
    summary.index_written = true;
  } else if (options.write_index && !report.errors.empty()) {
    summary.problems.push_back("index not rewritten: it has refused entries that rewriting would drop");
  }
  return summary;
}

namespace {

// Feasible entries not yet certified (matching options.only); counts the certified ones.
std::vector<size_t> refineCandidates(const LibraryIndex& index, const RefineLibraryOptions& options,
                                     RefineLibrarySummary* summary) {
  std::vector<size_t> candidates;
  for (size_t i = 0; i < index.entries.size(); ++i) {
    const LibraryEntry& e = index.entries[i];
    if (e.has_certification && e.certification.certified) ++summary->certified_before;
    if (!e.feasible || (e.has_certification && e.certification.certified)) continue;
    if (!options.only.empty() && e.id.find(options.only) == std::string::npos) continue;
    candidates.push_back(i);
  }
  return candidates;
}

std::string refineLine(const LibraryEntry& e, const RefineResult& r) {
  char line[512];
  std::snprintf(line, sizeof(line),
                "%-40s %s -> %s after %d rollouts (push %+.3f, last pair %+.3f, take-off %+.3f s, landing hip "
                "%+.2f rad, lean %+.3f rad; pos %.3f -> %.3f m, ori %.3f -> %.3f rad)",
                e.id.c_str(), r.before.success ? "PASS" : "FAIL", r.after.success ? "PASS" : "FAIL", r.rollouts,
                r.params.push_scale, r.params.last_pair_scale, r.params.takeoff_shift, r.params.landing_hip,
                r.params.push_lean,
                r.before.landing_position_error_m, r.after.landing_position_error_m,
                r.before.landing_orientation_error_rad, r.after.landing_orientation_error_rad);
  return line;
}

// Refines the candidates in parallel, each entry by one worker; shared results guarded by one mutex.
class RefineWorkers {
 public:
  RefineWorkers(const std::string& dir, const RobotModel& robot, const SimConfig& config,
                const ControllerFactory& factory, const RefineLibraryOptions& options,
                const std::vector<size_t>& candidates, LibraryIndex* index, RefineLibrarySummary* summary)
      : dir_(dir), robot_(robot), config_(config), factory_(factory), options_(options), candidates_(candidates),
        index_(*index), summary_(*summary), lines_(candidates.size()), changed_(candidates.size(), 0),
        results_(candidates.size()) {}

  void run() {
    std::vector<std::thread> threads;
    for (int j = 0; j < std::max(1, options_.jobs); ++j) threads.emplace_back([this] { work(); });
    for (auto& t : threads) t.join();
    summary_.lines = lines_;
    summary_.results = results_;
  }
  bool changed(size_t c) const { return changed_[c] != 0; }

 private:
  void work() {
    for (;;) {
      const size_t c = next_++;
      if (c >= candidates_.size()) return;
      refine(c, &index_.entries[candidates_[c]]);
    }
  }

  void refine(size_t c, LibraryEntry* entry) {
    LibraryEntry& e = *entry;
    RefineCandidateResult& res = results_[c];
    res.id = e.id;
    Trajectory plan;
    try {
      plan = readTrajectory(dir_ + "/" + e.file);
    } catch (const std::exception& ex) {
      problem(e.id + ": " + ex.what());
      reportProgress(e.id + ": " + ex.what(), false);
      return;
    }
    RefineOptions ro;
    ro.max_rollouts = options_.max_rollouts;
    const RefineResult r = refineTrajectory(robot_, config_, e.task, plan, factory_, ro);
    lines_[c] = refineLine(e, r);
    res.ran = true;
    res.before_success = r.before.success;
    res.after_success = r.after.success;
    res.rollouts = r.rollouts;
    res.before = r.before;
    res.after = r.after;
    if (r.after.success && !r.before.success) {
      adopt(c, r, &e);
    } else {
      recordNominal(r.before.success ? r.before : r.after, options_.judge_crc, &e);
      changed_[c] = 1;
    }
    res.certified = e.has_certification && e.certification.certified;
    reportProgress(e.id + (res.certified ? ": certified" : ": not certified") + " after " + std::to_string(r.rollouts) +
                       " rollouts",
                   res.certified);
  }

  // The refined trajectory replaces the entry's, certified afresh: the nominal run and new randomized
  // rollouts of the refined file, not the search.
  void adopt(size_t c, const RefineResult& r, LibraryEntry* e) {
    const std::string file = e->id + "_refined.traj";
    try {
      writeTrajectory(dir_ + "/" + file, r.trajectory);
      adoptRefinedTrajectory(file, r.trajectory, e);
      e->certification = certifyEntry(robot_, config_, *e, r.trajectory, factory_, RunOptions{}, options_.robust,
                                      options_.seed, options_.judge_crc);
      e->has_certification = true;
      changed_[c] = 1;
      results_[c].refined = true;
    } catch (const std::exception& ex) {
      problem(e->id + ": " + ex.what());
    }
  }

  void problem(const std::string& text) {
    std::lock_guard<std::mutex> lock(mutex_);
    summary_.problems.push_back(text);
  }

  void reportProgress(const std::string& label, bool success) {
    if (!options_.progress) return;
    std::lock_guard<std::mutex> lock(mutex_);
    options_.progress(++finished_, candidates_.size(), success, label);
  }

  const std::string& dir_;
  const RobotModel& robot_;
  const SimConfig& config_;
  const ControllerFactory& factory_;
  const RefineLibraryOptions& options_;
  const std::vector<size_t>& candidates_;
  LibraryIndex& index_;
  RefineLibrarySummary& summary_;
  std::vector<std::string> lines_;
  std::vector<char> changed_;  // not vector<bool>: workers write their own elements concurrently
  std::vector<RefineCandidateResult> results_;
  std::atomic<size_t> next_{0};
  std::mutex mutex_;
  size_t finished_ = 0;
};

}  // namespace

RefineLibrarySummary refineLibrary(const std::string& dir, const RobotModel& robot, const SimConfig& config,
                                   const ControllerFactory& factory, const RefineLibraryOptions& options) {
  RefineLibrarySummary summary;
  const std::string index_path = dir + "/index.yaml";
  IndexLoadReport report;
  LibraryIndex index = readLibraryIndex(index_path, &report, dir);
  summary.problems = report.errors;
  const std::vector<size_t> candidates = refineCandidates(index, options, &summary);
  summary.candidates = static_cast<int>(candidates.size());
  RefineWorkers workers(dir, robot, config, factory, options, candidates, &index, &summary);
  workers.run();
  for (const auto& e : index.entries)
    if (e.has_certification && e.certification.certified) ++summary.certified_after;
  for (size_t c = 0; c < candidates.size(); ++c)
    if (workers.changed(c) && index.entries[candidates[c]].certification.certified) ++summary.refined_passing;
  if (report.errors.empty()) {
    index.sortByEnergy();  // refined entries carry their own energy
    writeLibraryIndex(index_path, index);
    summary.index_written = true;
  } else {
    summary.problems.push_back("index not rewritten: it has refused entries that rewriting would drop");
  }
  return summary;
}

}  // namespace jump::sim
