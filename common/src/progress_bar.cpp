#include "jump/progress_bar.h"

#include <unistd.h>

#include <algorithm>
#include <cmath>

namespace jump {

bool ProgressBar::isTerminal(std::FILE* f) { return f && ::isatty(::fileno(f)); }

ProgressBar::ProgressBar(std::FILE* out, long todo, long resumed, ProgressStyle style)
    : out_(out), todo_(todo), resumed_(resumed), style_(std::move(style)), tty_(isTerminal(out)),
      start_(std::chrono::steady_clock::now()) {
  if (out_ && style_.terminal_only && !tty_) out_ = nullptr;
  if (!out_) return;
  if (resumed_ >= 0)
    std::fprintf(out_, "%s: %ld %s, %ld already finished (resumed)\n", style_.title.c_str(), todo_,
                 style_.items.c_str(), resumed_);
  else
    std::fprintf(out_, "%s: %ld %s\n", style_.title.c_str(), todo_, style_.items.c_str());
  std::fflush(out_);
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

std::string ProgressBar::line(long done, long good, long bad) const {
  const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  constexpr int kWidth = 30;
  const double frac = todo_ > 0 ? std::min(1.0, static_cast<double>(done) / todo_) : 1.0;
  const int fill = static_cast<int>(frac * kWidth);
  std::string bar(static_cast<size_t>(fill), '#');
  bar.append(static_cast<size_t>(kWidth - fill), '.');
  // ETA from the mean wall time per finished item (already reflects the parallelism).
  const std::string eta = done > 0 ? formatDuration(elapsed / done * (todo_ - done)) : "?";
  char buf[320];
  std::snprintf(buf, sizeof buf, "[%s] %ld/%ld %3.0f%% | %s %ld, %s %ld | %s elapsed, ETA %s", bar.c_str(), done,
                todo_, 100 * frac, style_.good.c_str(), good, style_.bad.c_str(), bad,
                formatDuration(elapsed).c_str(), eta.c_str());
  return buf;
}

void ProgressBar::taskDone(long done, long good, long bad, const std::string& label) {
  if (!out_) return;
  std::lock_guard<std::mutex> lock(mutex_);
  last_ = label;
  done_ = done, good_ = good, bad_ = bad;
  if (tty_ && style_.scroll)
    std::fprintf(out_, "\r\033[K%s\n%s", last_.c_str(), line(done, good, bad).c_str());
  else if (tty_)
    std::fprintf(out_, "\r\033[K%s | %s", line(done, good, bad).c_str(), last_.c_str());
  else
    std::fprintf(out_, "%s | %s\n", line(done, good, bad).c_str(), last_.c_str());
  std::fflush(out_);
}

void ProgressBar::tick(long done, long good, long bad) {
  if (!out_ || !tty_) return;
  std::lock_guard<std::mutex> lock(mutex_);
  if (style_.scroll) std::fprintf(out_, "\r\033[K%s", line(done, good, bad).c_str());
  else std::fprintf(out_, "\r\033[K%s | %s", line(done, good, bad).c_str(), last_.c_str());
  std::fflush(out_);
}

void ProgressBar::tick() {
  long done, good, bad;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    done = done_, good = good_, bad = bad_;
  }
  tick(done, good, bad);
}

void ProgressBar::finish(long done, long good, long bad) {
  if (!out_) return;
  std::lock_guard<std::mutex> lock(mutex_);
  if (tty_) std::fprintf(out_, "\r\033[K%s\n", line(done, good, bad).c_str());
  std::fflush(out_);
}

void ProgressBar::finish() {
  long done, good, bad;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    done = done_, good = good_, bad = bad_;
  }
  finish(done, good, bad);
}

ProgressTicker::ProgressTicker(ProgressBar* bar) : bar_(bar) {
  if (!bar_ || !bar_->terminal()) return;
  thread_ = std::thread([this] {
    std::unique_lock<std::mutex> lock(mutex_);
    while (!cv_.wait_for(lock, std::chrono::seconds(1), [this] { return stop_; })) bar_->tick();
  });
}

ProgressTicker::~ProgressTicker() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stop_ = true;
  }
  cv_.notify_all();
  if (thread_.joinable()) thread_.join();
}

}  // namespace jump
