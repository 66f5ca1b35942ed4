#pragma once
// Progress bar with ETA for long library builds (stderr). On a terminal it redraws one line; otherwise it
// prints one line per finished task so logs (Slurm, CI) stay readable.
#include <chrono>
#include <cstdio>
#include <string>

namespace jump::planner {

class ProgressBar {
 public:
  // `todo` = tasks to plan in this run (resumed ones excluded); `resumed` shown for context.
  ProgressBar(std::FILE* out, long todo, long resumed);
  // One task finished (label = its id and outcome).
  void taskDone(long done, long feasible, long infeasible, const std::string& label);
  // Periodic redraw on a terminal (updates the elapsed time and ETA); no-op otherwise.
  void tick(long done, long feasible, long infeasible);
  void finish(long done, long feasible, long infeasible);

  // "1h02m", "3m10s", "12s".
  static std::string formatDuration(double seconds);

 private:
  std::string line(long done, long feasible, long infeasible) const;
  std::FILE* out_;
  long todo_, resumed_;
  bool tty_;
  std::string last_;
  std::chrono::steady_clock::time_point start_;
};

}  // namespace jump::planner
