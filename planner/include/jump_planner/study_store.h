#pragma once
// A solver study on disk, so that a long study survives interruption (resume) and splits over machines
// (shards, then merge). OUT/runs.csv (or runs.partial.csv while running) holds one line per finished run,
// OUT/convergence.csv (convergence.partial.csv) the improvements of those runs, OUT/study-meta.txt what the
// runs depend on: the budget and checksums of the suite, robot and planner files.
#include <cstdint>
#include <set>
#include <string>
#include <vector>

#include "jump_planner/study_runner.h"

namespace jump::planner {

// "task|solver|mode|seed": one run of the matrix.
std::string studyRunKey(const std::string& task, const std::string& solver, const std::string& mode, uint64_t seed);

struct StoredStudy {
  std::vector<StudyRun> runs;     // from the runs CSV (no convergence history)
  std::string runs_csv;           // header + the complete lines of those runs
  std::string convergence_csv;    // header + the rows of those runs only
  std::set<std::string> keys;     // studyRunKey of every run
  bool partial = false;           // read from the *.partial.csv files of an interrupted study
};

// Reads DIR's runs.partial.csv if present, else runs.csv, with the matching convergence file. A line cut
// short by a kill (no final newline) is dropped, and so are convergence rows of runs without a run line,
// so a resumed run is not counted twice. Throws std::invalid_argument if DIR has no study or a run
// appears twice.
StoredStudy loadStoredStudy(const std::string& dir);

// The text of study-meta.txt: what must not change between the parts of one study.
std::string studyMeta(long budget, const std::string& suite_file, const std::string& robot_file,
                      const std::string& planner_file);

// Sorts runs in the plan's run order (seed, task, arm); runs of tasks or arms not in the plan go last.
void sortRunsInPlanOrder(const StudyPlan& plan, std::vector<StudyRun>* runs);

// Joins the finished studies of shard directories (each with runs.csv and the same study-meta.txt); given
// in shard order 1/n .. n/n, the runs come out in the plan's run order.
// Throws std::invalid_argument naming the directory that is unfinished, differs, or repeats a run.
StoredStudy mergeStoredStudies(const std::vector<std::string>& dirs, std::string* meta);

}  // namespace jump::planner
