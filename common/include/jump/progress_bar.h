#pragma once
// Progress bar with ETA for long runs, on stderr: library builds (jump_planner library), the solver study
// (jump_planner compare), certification and refinement (sim_jump --certify, --refine). On a terminal it
// redraws one line; otherwise it prints one line per finished item, so that logs (Slurm, CI) stay readable.
// Thread-safe: workers may report concurrently.
#include <chrono>
#include <condition_variable>
#include <cstdio>
#include <mutex>
#include <string>
#include <thread>

namespace jump {

struct ProgressStyle {
  std::string title = "library";   // prefix of the header line
  std::string items = "task(s) to plan";
  std::string good = "feasible", bad = "infeasible";  // what the two counts are
  // On a terminal: each finished item's label scrolls up as its own line, the bar stays below (compare,
  // certify). Off: the bar and the last label share one line (library).
  bool scroll = false;
  // Without a terminal, print nothing (no line per item): for tools whose stderr already has a line per item.
  bool terminal_only = false;
};

class ProgressBar {
 public:
  // `todo` = items of this run (resumed ones excluded); `resumed` shown for context (< 0: not shown).
  ProgressBar(std::FILE* out, long todo, long resumed, ProgressStyle style = {});
  // One item finished (label = its id and outcome).
  void taskDone(long done, long good, long bad, const std::string& label);
  // Periodic redraw on a terminal (updates the elapsed time and ETA); no-op otherwise.
  void tick(long done, long good, long bad);
  void tick();  // with the counts of the last taskDone
  void finish(long done, long good, long bad);
  void finish();

  bool terminal() const { return tty_; }
  // "1h02m", "3m10s", "12s".
  static std::string formatDuration(double seconds);
  // Whether `f` is a terminal (isatty).
  static bool isTerminal(std::FILE* f);

 private:
  std::string line(long done, long good, long bad) const;
  std::FILE* out_;
  long todo_, resumed_;
  ProgressStyle style_;
  bool tty_;
  std::string last_;
  long done_ = 0, good_ = 0, bad_ = 0;
  std::chrono::steady_clock::time_point start_;
  std::mutex mutex_;
};

// Calls bar.tick() once a second from its own thread while it lives (the elapsed time and ETA stay current
// through long items on a terminal).
class ProgressTicker {
 public:
  explicit ProgressTicker(ProgressBar* bar);
  ~ProgressTicker();
  ProgressTicker(const ProgressTicker&) = delete;
  ProgressTicker& operator=(const ProgressTicker&) = delete;

 private:
  ProgressBar* bar_;
  std::mutex mutex_;
  std::condition_variable cv_;
  bool stop_ = false;
  std::thread thread_;
};

}  // namespace jump
