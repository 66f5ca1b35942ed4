#pragma once
// Shared fixtures of the library tests and benchmarks: synthetic trajectories and entries, a deterministic
// fake planner (no optimisation, so build/resume/merge tests run in milliseconds), temp directories.
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <thread>
#include <vector>
#include <unistd.h>

#include "jump/library_index.h"
#include "jump/trajectory.h"
#include "jump_planner/library_builder.h"

namespace jump::testing_lib {

// A short trajectory whose values depend on `salt` (so files differ).
inline Trajectory syntheticTrajectory(double salt, int frames = 20) {
  Trajectory t;
  t.info.frame_rate_hz = 200;
  t.info.takeoff_time = 0.05;
  t.info.touchdown_time = 0.08;
  for (int i = 0; i < frames; ++i) {
    TrajectoryFrame f;
    f.t = i * 0.005;
    f.phase = i < 10 ? JumpPhase::kFourFeet : JumpPhase::kFlight;
    for (int l = 0; l < kNumLegs; ++l) {
      f.contact[l] = i < 10;
      f.foot_force_W[l] = Vec3(0, 0, i < 10 ? 25.0 : 0.0);  // Eigen members start uninitialised
    }
    f.body_pos_W = Vec3(0.01 * i, 0, 0.3);
    for (int j = 0; j < kNumJoints; ++j) f.q[j] = 0.1 * std::sin(salt + i + j);
    t.frames.push_back(f);
  }
  return t;
}

inline LibraryEntry syntheticEntry(const std::string& id, const JumpTask& task, double energy) {
  LibraryEntry e;
  e.id = id;
  e.task = task;
  e.file = id + ".traj";
  e.feasible = true;
  e.pos_d = Vec3(task.distance, 0, 0.3);
  e.rpy_d = task.targetRpy();
  e.optimal_energy_cost = energy;
  e.optimal_design = {0.2, 0.2, 0.3};
  e.optimal_3phase_time = Vec3(0.2, 0.2, 0.3);
  e.solver = "fake";
  return e;
}

// Deterministic in (task, budget, seed): energy and feasibility follow the seed, `seconds` is real wall time
// (so index comparisons must ignore it, as they must for real plans). Every 5th seed is infeasible.
inline planner::TaskPlanner fakePlanner(int sleep_ms = 0) {
  return [sleep_ms](const planner::LibraryTaskSpec& t, long budget, int) {
    const auto t0 = std::chrono::steady_clock::now();
    if (sleep_ms > 0) std::this_thread::sleep_for(std::chrono::milliseconds(sleep_ms));
    planner::TaskPlanOutcome out;
    LibraryEntry& e = out.entry;
    e.feasible = t.seed % 5 != 0;
    if (!e.feasible) e.violated = {"obstacle_avoidance"};
    e.optimal_energy_cost = 10.0 + static_cast<double>(t.seed % 1000) / 10.0 + 1e-6 * static_cast<double>(budget);
    e.optimal_design = {static_cast<double>(t.seed % 97), static_cast<double>(budget)};
    e.optimal_3phase_time = Vec3(0.2, 0.2, 0.3);
    e.pos_d = Vec3(t.task.distance, 0, 0.3);
    e.rpy_d = t.task.targetRpy();
    e.solver = t.solver;
    e.evaluations = budget;
    if (e.feasible) out.trajectory = syntheticTrajectory(static_cast<double>(t.seed % 1000));
    e.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    return out;
  };
}

// Directories made by freshDir, removed when the test process exits normally (forked children _exit).
struct TempDirs {
  std::vector<std::filesystem::path> paths;
  ~TempDirs() {
    std::error_code ec;
    for (const auto& p : paths) std::filesystem::remove_all(p, ec);
  }
};
inline TempDirs& tempDirs() {
  static TempDirs dirs;
  return dirs;
}

// A fresh empty directory under the system temp dir.
inline std::string freshDir(const std::string& name) {
  const std::filesystem::path p =
      std::filesystem::temp_directory_path() / ("jump_library_" + name + "_" + std::to_string(::getpid()));
  std::filesystem::remove_all(p);
  std::filesystem::create_directories(p);
  tempDirs().paths.push_back(p);
  return p.string();
}

// The index text with wall-clock fields zeroed: equal for equal builds.
inline std::string canonicalIndex(const std::string& dir) {
  IndexLoadReport report;
  LibraryIndex idx = readLibraryIndex(dir + "/index.yaml", &report, dir);
  for (auto& e : idx.entries) e.seconds = 0;
  std::string text = encodeLibraryIndex(idx);
  for (const auto& err : report.errors) text += "# error: " + err + "\n";
  return text;
}

}  // namespace jump::testing_lib
