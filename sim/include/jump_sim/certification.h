#pragma once
// Closed-loop certification of a trajectory library (paper III-E): every feasible entry is played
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

// Called after each finished run or entry (from a worker thread, serialised): `done` of `total` finished so
// far, whether this one succeeded, and a label (entry id, rollout, outcome). For progress bars.
using CertifyProgress = std::function<void(size_t done, size_t total, bool success, const std::string& label)>;

struct CertifyOptions {
  RunOptions run;
  int jobs = 1;                 // runs in parallel (each thread its own plant and controller)
  std::string only;             // substring of entry ids to run ("" = all)
  bool write_index = true;      // false: report only
  int robust = 0;               // randomized rollouts per entry besides the nominal run (perturbation.h)
  uint64_t seed = 1;            // perturbation seed: rollout k of entry E is samplePerturbation(seed, E, k)
  uint32_t judge_crc = 0;       // recorded in each certificate (judgeCrc)
  CertifyProgress progress;     // after each run (nominal or rollout)
};

struct CertifyResult {
  std::string id;
  std::string family;
  bool ran = false;             // false: infeasible or its file could not be read
  bool attempted = false;       // selected and feasible: a run was due (a due run that did not happen uncertifies)
  std::string skipped_reason;
  JumpMetrics metrics;                 // the nominal run
  std::vector<JumpMetrics> rollouts;   // the randomized rollouts, in rollout order
  CertificationRecord record;          // what goes into the index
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
// A refined plan is certified afresh after the search: its nominal run and `robust` new randomized rollouts (not
// the search's own runs).
struct RefineLibraryOptions {
  int max_rollouts = 40;
  int jobs = 1;
  std::string only;
  int robust = 0;
  uint64_t seed = 1;
  uint32_t judge_crc = 0;
  CertifyProgress progress;  // after each candidate (success: it passes now)
};
struct RefineCandidateResult {
  std::string id;
  bool ran = false;                    // false: its file could not be read (a problem says why)
  bool before_success = false, after_success = false;
  int rollouts = 0;                    // of the search
  bool refined = false;                // a refined plan was written (<id>_refined.traj)
  bool certified = false;              // the entry's certificate after the pass
  JumpMetrics before, after;           // the plan's own run and the best attempt's
};
struct RefineLibrarySummary {
  int candidates = 0, refined_passing = 0, certified_before = 0, certified_after = 0;
  bool index_written = false;
  std::vector<std::string> problems;
  std::vector<std::string> lines;  // one human-readable line per candidate
  std::vector<RefineCandidateResult> results;  // per candidate, in index order
};
RefineLibrarySummary refineLibrary(const std::string& library_dir, const RobotModel& robot, const SimConfig& config,
                                   const ControllerFactory& factory, const RefineLibraryOptions& options);

// One run of `trajectory` for `task`: rollout < 0 is the nominal run (the config as it is), rollout k >= 0 the
// randomized rollout samplePerturbation(config.randomization, seed, entry_id, k).
JumpMetrics runRollout(const RobotModel& robot, const SimConfig& config, const JumpTask& task,
                       const Trajectory& trajectory, const ControllerFactory& factory, const RunOptions& run,
                       const std::string& entry_id, uint64_t seed, int rollout);
// The certificate from a nominal run and its randomized rollouts (none: a nominal-only certificate).
CertificationRecord summarizeCertification(const JumpMetrics& nominal, const std::vector<JumpMetrics>& rollouts,
                                           uint64_t seed, bool refined, uint32_t judge_crc);
// Nominal run plus `robust` rollouts, one after the other.
CertificationRecord certifyEntry(const RobotModel& robot, const SimConfig& config, const LibraryEntry& entry,
                                 const Trajectory& trajectory, const ControllerFactory& factory,
                                 const RunOptions& run, int robust, uint64_t seed, uint32_t judge_crc,
                                 JumpMetrics* nominal = nullptr);
// The trajectory file of a refined plan (refineLibrary names them <id>_refined.traj).
bool isRefinedFile(const std::string& file);
// CRC-32 of the judge: the canonical text of `config` (encodeSimConfig, command-line overrides included)
// followed by the bytes of the robot config file. Throws ConfigError when the file cannot be read.
uint32_t judgeCrc(const SimConfig& config, const std::string& robot_config_path);

CertifySummary certifyLibrary(const std::string& library_dir, const RobotModel& robot, const SimConfig& config,
                              const ControllerFactory& factory, const CertifyOptions& options);

}  // namespace jump::sim
