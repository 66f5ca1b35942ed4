#pragma once
// Shared machinery of the hand-written DE variants: counter-based random streams (one per individual per
// generation, derived from the seed, so results do not depend on the thread count), a thread pool that
// evaluates a batch in parallel, and the run bookkeeping (best so far, history, stops).
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

#include "jump_planner/optimizer.h"

namespace jump::planner {

// SplitMix64 finaliser: a good hash of a 64-bit counter.
inline uint64_t splitmix64(uint64_t x) {
  x += 0x9E3779B97F4A7C15ull;
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ull;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBull;
  return x ^ (x >> 31);
}

// xoshiro256** seeded from (seed, stream a, stream b).
class Rng {
 public:
  Rng(uint64_t seed, uint64_t a, uint64_t b) {
    uint64_t x = splitmix64(seed ^ splitmix64(a * 0x632BE59BD9B4E019ull + b + 1));
    for (auto& w : s_) w = x = splitmix64(x);
  }
  uint64_t next() {
    const uint64_t r = rotl(s_[1] * 5, 7) * 9, t = s_[1] << 17;
    s_[2] ^= s_[0];
    s_[3] ^= s_[1];
    s_[1] ^= s_[2];
    s_[0] ^= s_[3];
    s_[2] ^= t;
    s_[3] = rotl(s_[3], 45);
    return r;
  }
  double uniform() { return (next() >> 11) * 0x1.0p-53; }  // [0, 1)
  double uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }
  int index(int n) { return static_cast<int>(uniform() * n); }  // [0, n)
  double normal(double mean, double sd);
  double cauchy(double loc, double scale);

 private:
  static uint64_t rotl(uint64_t x, int k) { return (x << k) | (x >> (64 - k)); }
  uint64_t s_[4];
};

// Evaluates batches of points on a fixed set of threads; results land by index (deterministic).
class ParallelEvaluator {
 public:
  ParallelEvaluator(const Problem& problem, int threads);
  ~ParallelEvaluator();
  ParallelEvaluator(const ParallelEvaluator&) = delete;
  ParallelEvaluator& operator=(const ParallelEvaluator&) = delete;
  // xs: n points of dimension D, row-major; out: n evaluations.
  void evaluate(const std::vector<double>& xs, int n, std::vector<Evaluation>* out);
  int threads() const { return static_cast<int>(workers_.size()) + 1; }

 private:
  void work();
  void runShare();
  const Problem& problem_;
  std::vector<std::thread> workers_;
  std::mutex mu_;
  std::condition_variable cv_start_, cv_done_;
  uint64_t generation_ = 0;
  int busy_ = 0;
  bool stop_ = false;
  const std::vector<double>* xs_ = nullptr;
  std::vector<Evaluation>* out_ = nullptr;
  int n_ = 0;
  std::atomic<int> next_{0};
};

// Best-so-far, history, first feasible and the stop rules of one run.
class RunTracker {
 public:
  RunTracker(const Problem& problem, const OptimizerSettings& settings);
  // Records a batch evaluated in order (the evaluation count advances by n). Returns true if the best improved.
  bool record(const std::vector<double>& xs, const std::vector<Evaluation>& evals, int n);
  bool shouldStop();          // budget, target or stagnation reached (sets the reason)
  long remaining() const { return settings_.max_evaluations - result_.evaluations; }
  long evaluations() const { return result_.evaluations; }
  const Evaluation& best() const { return result_.best; }
  const std::vector<double>& bestX() const { return result_.best_x; }
  void generationDone();      // progress callback
  OptimizerResult finish();
  double seconds() const;
  static bool better(const Evaluation& a, const Evaluation& b) { return a.fitness < b.fitness; }

 private:
  const Problem& problem_;
  OptimizerSettings settings_;
  OptimizerResult result_;
  bool has_best_ = false;
  long last_improvement_ = 0;
  std::chrono::steady_clock::time_point start_;
};

int resolveThreads(int requested);

}  // namespace jump::planner
