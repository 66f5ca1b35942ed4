#include "jump_sim/certification.h"

#include <atomic>
#include <mutex>
#include <thread>

#include <cstdio>
#include <filesystem>

#include "jump_sim/mujoco_plant.h"
#include "jump_sim/refinement.h"

namespace jump::sim {

CertifySummary certifyLibrary(const std::string& dir, const RobotModel& robot, const SimConfig& config,
                              const ControllerFactory& factory, const CertifyOptions& options) {
  CertifySummary summary;
  const std::string index_path = dir + "/index.yaml";
  IndexLoadReport report;
  LibraryIndex index = readLibraryIndex(index_path, &report, dir);  // throws ConfigError if unreadable
  summary.problems = report.errors;
  summary.entries = static_cast<int>(index.entries.size());
  summary.results.resize(index.entries.size());

  std::atomic<size_t> next{0};
  std::mutex mutex;
  auto worker = [&] {
    for (;;) {
      const size_t i = next++;
      if (i >= index.entries.size()) return;
      const LibraryEntry& e = index.entries[i];
      CertifyResult& r = summary.results[i];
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
      Trajectory traj;
      try {
        traj = readTrajectory(dir + "/" + e.file);
      } catch (const std::exception& ex) {
        r.skipped_reason = ex.what();
        std::lock_guard<std::mutex> lock(mutex);
        summary.problems.push_back(e.id + ": " + ex.what());
        continue;
      }
      try {
        MujocoPlant plant(robot, config, &e.task);
        auto controller = factory(e.task, traj);
        RunOptions run = options.run;
        run.plan = &traj;
        r.metrics = runClosedLoop(plant, *controller, e.task, run);
        r.ran = true;
      } catch (const std::exception& ex) {
        r.skipped_reason = std::string("run failed: ") + ex.what();
      }
    }
  };
  const int jobs = std::max(1, options.jobs);
  std::vector<std::thread> threads;
  for (int j = 0; j < jobs; ++j) threads.emplace_back(worker);
  for (auto& t : threads) t.join();

  for (size_t i = 0; i < index.entries.size(); ++i) {
    const CertifyResult& r = summary.results[i];
    LibraryEntry& e = index.entries[i];
    if (!r.ran) {
      // Its file no longer reads or its run threw: an old certificate must not outlive that.
      if (r.attempted) e.has_certification = false;
      continue;
    }
    ++summary.ran;
    if (r.metrics.success) ++summary.passed;
    e.has_certification = true;
    e.certification.certified = r.metrics.success;
    e.certification.landing_position_error_m = r.metrics.landing_position_error_m;
    e.certification.landing_orientation_error_rad = r.metrics.landing_orientation_error_rad;
    e.certification.non_foot_contacts = r.metrics.non_foot_contacts;
    e.certification.stood_after = r.metrics.stood_after;
    e.certification.peak_torque_nm = r.metrics.peak_torque_nm;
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
void recordCertification(const JumpMetrics& m, LibraryEntry* e) {
  e->has_certification = true;
  e->certification.certified = m.success;
  e->certification.landing_position_error_m = m.landing_position_error_m;
  e->certification.landing_orientation_error_rad = m.landing_orientation_error_rad;
  e->certification.non_foot_contacts = m.non_foot_contacts;
  e->certification.stood_after = m.stood_after;
  e->certification.peak_torque_nm = m.peak_torque_nm;
}
}  // namespace

RefineLibrarySummary refineLibrary(const std::string& dir, const RobotModel& robot, const SimConfig& config,
                                   const ControllerFactory& factory, const RefineLibraryOptions& options) {
  RefineLibrarySummary summary;
  const std::string index_path = dir + "/index.yaml";
  IndexLoadReport report;
  LibraryIndex index = readLibraryIndex(index_path, &report, dir);
  summary.problems = report.errors;
  std::vector<size_t> candidates;
  for (size_t i = 0; i < index.entries.size(); ++i) {
    const LibraryEntry& e = index.entries[i];
    if (e.has_certification && e.certification.certified) ++summary.certified_before;
    if (!e.feasible || (e.has_certification && e.certification.certified)) continue;
    if (!options.only.empty() && e.id.find(options.only) == std::string::npos) continue;
    candidates.push_back(i);
  }
  summary.candidates = static_cast<int>(candidates.size());
  std::vector<std::string> lines(candidates.size());
  std::vector<bool> changed(candidates.size(), false);
  std::atomic<size_t> next{0};
  std::mutex mutex;
  auto worker = [&] {
    for (;;) {
      const size_t c = next++;
      if (c >= candidates.size()) return;
      LibraryEntry& e = index.entries[candidates[c]];
      Trajectory plan;
      try {
        plan = readTrajectory(dir + "/" + e.file);
      } catch (const std::exception& ex) {
        std::lock_guard<std::mutex> lock(mutex);
        summary.problems.push_back(e.id + ": " + ex.what());
        continue;
      }
      RefineOptions ro;
      ro.max_rollouts = options.max_rollouts;
      const RefineResult r = refineTrajectory(robot, config, e.task, plan, factory, ro);
      char line[512];
      std::snprintf(line, sizeof(line),
                    "%-40s %s -> %s after %d rollouts (push %+.3f, last pair %+.3f, take-off %+.3f s, landing hip "
                    "%+.2f rad, lean %+.3f rad; pos %.3f -> %.3f m, ori %.3f -> %.3f rad)",
                    e.id.c_str(), r.before.success ? "PASS" : "FAIL", r.after.success ? "PASS" : "FAIL", r.rollouts,
                    r.params.push_scale, r.params.last_pair_scale, r.params.takeoff_shift, r.params.landing_hip,
                    r.params.push_lean,
                    r.before.landing_position_error_m, r.after.landing_position_error_m,
                    r.before.landing_orientation_error_rad, r.after.landing_orientation_error_rad);
      lines[c] = line;
      if (r.after.success && !r.before.success) {
        const std::string file = e.id + "_refined.traj";
        try {
          writeTrajectory(dir + "/" + file, r.trajectory);
          e.file = file;
          recordCertification(r.after, &e);
          changed[c] = true;
        } catch (const std::exception& ex) {
          std::lock_guard<std::mutex> lock(mutex);
          summary.problems.push_back(e.id + ": " + ex.what());
        }
      } else {
        recordCertification(r.before.success ? r.before : r.after, &e);
        changed[c] = true;
      }
    }
  };
  std::vector<std::thread> threads;
  for (int j = 0; j < std::max(1, options.jobs); ++j) threads.emplace_back(worker);
  for (auto& t : threads) t.join();
  summary.lines = lines;
  for (const auto& e : index.entries)
    if (e.has_certification && e.certification.certified) ++summary.certified_after;
  for (size_t c = 0; c < candidates.size(); ++c)
    if (changed[c] && index.entries[candidates[c]].certification.certified) ++summary.refined_passing;
  if (report.errors.empty()) {
    writeLibraryIndex(index_path, index);
    summary.index_written = true;
  } else {
    summary.problems.push_back("index not rewritten: it has refused entries that rewriting would drop");
  }
  return summary;
}

}  // namespace jump::sim
