#pragma once
// The pre-motion library's YAML index (paper III-E; docs/file-formats.md).
// Field names follow the authors' controller fork where it had them (pos_d, rpy_d, optimal_energy_cost,
// optimal_3phase_time, ...).
#include <cstdint>
#include <string>
#include <vector>

#include "jump/jump_task.h"

namespace jump {

// Closed-loop result of playing the entry in the simulator (filled by the certification pass). The first
// fields are the nominal run's (the judge config unperturbed); the robust fields summarise `rollouts`
// randomized rollouts (sim_jump --certify --robust N). Success is counted at two bars: the default 10 cm /
// 10 deg and the tightened 5 cm / 5 deg (`_tight`).
struct CertificationRecord {
  bool certified = false;             // the nominal run succeeded (10 cm / 10 deg)
  bool certified_tight = false;       // ... and within 5 cm / 5 deg
  double landing_position_error_m = 0;       // nominal run, horizontal distance of B from the target, W
  double landing_orientation_error_rad = 0;  // nominal run, geodesic angle to the target attitude
  int non_foot_contacts = 0;
  bool stood_after = false;
  double peak_torque_nm = 0;
  // Randomized rollouts behind success_rate; 0 = a nominal-only certificate, whose rates and worst cases are
  // the nominal run's own (1 or 0, its errors).
  int rollouts = 0;
  uint64_t seed = 0;                  // perturbation seed of the rollouts
  double success_rate = 0;            // fraction of the rollouts that succeeded at 10 cm / 10 deg
  double success_rate_tight = 0;      // ... at 5 cm / 5 deg
  double worst_landing_position_error_m = 0;       // largest over the rollouts (every rollout, failed ones too)
  double worst_landing_orientation_error_rad = 0;  // largest over the rollouts
  bool refined = false;               // the entry's file is a refined trajectory (sim_jump --refine)
  uint32_t judge_crc = 0;             // CRC-32 of the judge config that gave it (0 = not recorded)
};
// The record of a nominal-only certificate from its run: rates and worst cases from the run itself.
void setNominalOnlyRecord(CertificationRecord* record);

struct LibraryEntry {
  std::string id;        // unique within the library
  JumpTask task;         // family, distance, rotation, landing surface, obstacles
  std::string file;      // trajectory file name, relative to the library directory
  bool feasible = false; // the planner found a plan satisfying every constraint group
  std::vector<std::string> violated;  // groups still violated when not feasible
  Vec3 pos_d = Vec3::Zero();          // m, target landing CoM position, world
  Vec3 rpy_d = Vec3::Zero();          // rad, target landing orientation
  double optimal_energy_cost = 0;     // J, integral of |tau qd| over all joints
  std::vector<double> optimal_design; // the optimum design vector D
  Vec3 optimal_3phase_time = Vec3::Zero();  // s, (d1, d2, d3) phase durations
  std::string solver;                 // solver that produced it
  uint64_t seed = 0;
  long evaluations = 0;
  double seconds = 0;
  bool has_certification = false;
  CertificationRecord certification;
};

struct LibraryIndex {
  int version = 1;
  std::string robot;                  // robot model name the library was planned for
  std::vector<LibraryEntry> entries;  // sorted by optimal_energy_cost, infeasible entries last
  void sortByEnergy();
};

// Problems found while reading: the valid entries are kept, each bad one is reported here.
struct IndexLoadReport {
  std::vector<std::string> errors;  // one line per refused entry, naming the entry and the problem
};

void writeLibraryIndex(const std::string& path, const LibraryIndex& index);  // atomic
std::string encodeLibraryIndex(const LibraryIndex& index);
// Reads the index. Entries missing a field, with an unknown family or duplicate id are refused and listed
// in the report; with `library_dir` given, entries naming a missing file are refused too. Throws
// ConfigError only when the file itself cannot be read or parsed.
LibraryIndex readLibraryIndex(const std::string& path, IndexLoadReport* report,
                              const std::string& library_dir = "");
LibraryIndex decodeLibraryIndex(const std::string& yaml_text, IndexLoadReport* report,
                                const std::string& library_dir = "");

}  // namespace jump
