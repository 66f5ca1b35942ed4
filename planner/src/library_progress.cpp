#include "jump_planner/library_progress.h"

#include <unistd.h>

#include <cmath>

namespace jump::planner {

ProgressBar::ProgressBar(std::FILE* out, long todo, long resumed)
    : out_(out), todo_(todo), resumed_(resumed), tty_(out && ::isatty(::fileno(out))),
      start_(std::chrono::steady_clock::now()) {
  if (out_)
    std::fprintf(out_, "library: %ld task(s) to plan, %ld already finished (resumed)\n", todo_, resumed_);
}

std::string ProgressBar::formatDuration(double s) {
  if (!std::isfinite(s) || s < 0) return "?";
  char buf[32];
  const long t = std::lround(s);
  if (t >= 3600) std::snprintf(buf, sizeof buf, "%ldh%02ldm", t / 3600, (t % 3600) / 60);
  else if (t >= 60) std::snprintf(buf, sizeof buf, "%ldm%02lds", t / 60, t % 60);
  else std::snprintf(buf, sizeof buf, "%lds", t);
  return buf;
}

std::string ProgressBar::line(long done, long feasible, long infeasible) const {
  const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  constexpr int kWidth = 30;
  const double frac = todo_ > 0 ? static_cast<double>(done) / todo_ : 1.0;
  const int fill = static_cast<int>(frac * kWidth);
  std::string bar(static_cast<size_t>(fill), '#');
  bar.append(static_cast<size_t>(kWidth - fill), '.');
  // ETA from the mean wall time per finished task (already reflects the parallelism).
  const std::string eta = done > 0 ? formatDuration(elapsed / done * (todo_ - done)) : "?";
  char buf[256];
  std::snprintf(buf, sizeof buf, "[%s] %ld/%ld %3.0f%% | feasible %ld, infeasible %ld | %s elapsed, ETA %s",
                bar.c_str(), done, todo_, 100 * frac, feasible, infeasible, formatDuration(elapsed).c_str(),
                eta.c_str());
  return buf;
}

void ProgressBar::taskDone(long done, long feasible, long infeasible, const std::string& label) {
  if (!out_) return;
  last_ = label;
  if (tty_) std::fprintf(out_, "\r\033[K%s | %s", line(done, feasible, infeasible).c_str(), last_.c_str());
  else std::fprintf(out_, "%s | %s\n", line(done, feasible, infeasible).c_str(), last_.c_str());
  std::fflush(out_);
}

void ProgressBar::tick(long done, long feasible, long infeasible) {
  if (!out_ || !tty_) return;
  std::fprintf(out_, "\r\033[K%s | %s", line(done, feasible, infeasible).c_str(), last_.c_str());
  std::fflush(out_);
}

void ProgressBar::finish(long done, long feasible, long infeasible) {
  if (!out_) return;
  if (tty_) std::fprintf(out_, "\r\033[K%s\n", line(done, feasible, infeasible).c_str());
  std::fflush(out_);
}

}  // namespace jump::planner
