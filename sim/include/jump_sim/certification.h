#pragma once
// Closed-loop certification of a trajectory library (paper III-E + issue 7): every feasible entry is played
// in MuJoCo with the controller in the loop for its own task; the result goes into the index as
// `certification` (jump::CertificationRecord), written atomically with jump::writeLibraryIndex.
// An index with refused entries is not rewritten (that would drop them): the problems are reported instead.
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "jump/library_index.h"
#include "jump/robot_model.h"
#include "jump/trajectory.h"
#include "jump_sim/jump_run.h"
#include "jump_sim/loop_controller.h"
#include "jump_sim/sim_config.h"

namespace jump::sim {

// Makes the controller that plays `trajectory` for `task` (fsm or playback).
using ControllerFactory =
    std::function<std::unique_ptr<LoopController>(const JumpTask& task, const Trajectory& trajectory)>;

struct CertifyOptions {
  RunOptions run;
  int jobs = 1;                 // entries run in parallel (each thread its own plant and controller)
  std::string only;             // substring of entry ids to run ("" = all)
  bool write_index = true;      // false: report only
};

struct CertifyResult {
  std::string id;
  std::string family;
  bool ran = false;             // false: infeasible or its file could not be read
  bool attempted = false;       // selected and feasible: a run was due (a due run that did not happen uncertifies)
  std::string skipped_reason;
  JumpMetrics metrics;
};

struct CertifySummary {
  int entries = 0, ran = 0, passed = 0;
  bool index_written = false;
  std::vector<std::string> problems;  // index load problems, unreadable trajectories
  std::vector<CertifyResult> results;
};

// Refinement pass (refinement.h) over the entries of `library_dir` that are feasible and not certified:
// each is tuned with MuJoCo rollouts; a refined plan that succeeds is written as <id>_refined.traj (the
// planner's file stays), the entry's `file` points to it and its certification is updated. Entries whose
// refinement still fails keep their file and get the best attempt's certification record.
struct RefineLibraryOptions {
  int max_rollouts = 40;
  int jobs = 1;
  std::string only;
};
struct RefineLibrarySummary {
  int candidates = 0, refined_passing = 0, certified_before = 0, certified_after = 0;
  bool index_written = false;
  std::vector<std::string> problems;
  std::vector<std::string> lines;  // one human-readable line per candidate
};
RefineLibrarySummary refineLibrary(const std::string& library_dir, const RobotModel& robot, const SimConfig& config,
                                   const ControllerFactory& factory, const RefineLibraryOptions& options);

CertifySummary certifyLibrary(const std::string& library_dir, const RobotModel& robot, const SimConfig& config,
                              const ControllerFactory& factory, const CertifyOptions& options);

}  // namespace jump::sim
