#include "optimisers/optimizer_support.h"

#include <cmath>

namespace jump::planner {

double Rng::normal(double mean, double sd) {
  // Box-Muller (one value per call keeps the stream's consumption fixed).
  const double u1 = 1.0 - uniform(), u2 = uniform();
  return mean + sd * std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * M_PI * u2);
}

double Rng::cauchy(double loc, double scale) { return loc + scale * std::tan(M_PI * (uniform() - 0.5)); }

int resolveThreads(int requested) {
  if (requested > 0) return requested;
  const unsigned hw = std::thread::hardware_concurrency();
  return hw > 0 ? static_cast<int>(hw) : 1;
}

ParallelEvaluator::ParallelEvaluator(const Problem& problem, int threads) : problem_(problem) {
  const int n = resolveThreads(threads);
  for (int i = 1; i < n; ++i) workers_.emplace_back([this] { work(); });
}

ParallelEvaluator::~ParallelEvaluator() {
  {
    std::lock_guard<std::mutex> lock(mu_);
    stop_ = true;
  }
  cv_start_.notify_all();
  for (auto& w : workers_) w.join();
}

void ParallelEvaluator::runShare() {
  const int D = problem_.dimension();
  for (int i = next_.fetch_add(1); i < n_; i = next_.fetch_add(1))
    (*out_)[i] = problem_.evaluate(xs_->data() + static_cast<size_t>(i) * D);
}

void ParallelEvaluator::work() {
  uint64_t seen = 0;
  for (;;) {
    {
      std::unique_lock<std::mutex> lock(mu_);
      cv_start_.wait(lock, [&] { return stop_ || generation_ != seen; });
      if (stop_) return;
      seen = generation_;
    }
    runShare();
    {
      std::lock_guard<std::mutex> lock(mu_);
      if (--busy_ == 0) cv_done_.notify_one();
    }
  }
}

void ParallelEvaluator::evaluate(const std::vector<double>& xs, int n, std::vector<Evaluation>* out) {
  out->resize(static_cast<size_t>(std::max(n, static_cast<int>(out->size()))));
  xs_ = &xs;
  out_ = out;
  n_ = n;
  next_ = 0;
  if (workers_.empty()) {
    runShare();
    return;
  }
  {
    std::lock_guard<std::mutex> lock(mu_);
    busy_ = static_cast<int>(workers_.size());
    ++generation_;
  }
  cv_start_.notify_all();
  runShare();
  std::unique_lock<std::mutex> lock(mu_);
  cv_done_.wait(lock, [&] { return busy_ == 0; });
}

RunTracker::RunTracker(const Problem& problem, const OptimizerSettings& settings)
    : problem_(problem), settings_(settings), start_(std::chrono::steady_clock::now()) {}

double RunTracker::seconds() const {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
}

bool RunTracker::record(const std::vector<double>& xs, const std::vector<Evaluation>& evals, int n) {
  const int D = problem_.dimension();
  bool improved = false;
  for (int i = 0; i < n; ++i) {
    ++result_.evaluations;
    const Evaluation& e = evals[i];
    if (e.feasible && result_.evaluations_to_first_feasible < 0) {
      result_.evaluations_to_first_feasible = result_.evaluations;
      result_.seconds_to_first_feasible = seconds();
    }
    if (!has_best_ || better(e, result_.best)) {
      has_best_ = true;
      result_.best = e;
      result_.best_x.assign(xs.begin() + static_cast<long>(i) * D, xs.begin() + static_cast<long>(i + 1) * D);
      last_improvement_ = result_.evaluations;
      ConvergencePoint p;
      p.evaluations = result_.evaluations;
      p.best_fitness = e.fitness;
      p.best_tier = e.worst_tier;
      p.seconds = seconds();
      result_.history.push_back(p);
      if (e.feasible) result_.feasible_trail.push_back(result_.best_x);
      improved = true;
    }
  }
  return improved;
}

bool RunTracker::shouldStop() {
  if (result_.evaluations >= settings_.max_evaluations) {
    result_.stop_reason = "budget";
    return true;
  }
  if (has_best_ && result_.best.fitness <= settings_.target_fitness) {
    result_.stop_reason = "target";
    return true;
  }
  if (settings_.stagnation_evaluations > 0 && result_.evaluations - last_improvement_ >= settings_.stagnation_evaluations) {
    result_.stop_reason = "stagnation";
    return true;
  }
  if (settings_.feasible_patience > 0 && result_.evaluations_to_first_feasible < 0 &&
      result_.evaluations >= settings_.feasible_patience) {
    result_.stop_reason = "patience";
    return true;
  }
  return false;
}

void RunTracker::generationDone() {
  if (!settings_.progress || !has_best_) return;
  ConvergencePoint p;
  p.evaluations = result_.evaluations;
  p.best_fitness = result_.best.fitness;
  p.best_tier = result_.best.worst_tier;
  p.seconds = seconds();
  settings_.progress(p);
}

OptimizerResult RunTracker::finish() {
  result_.seconds = seconds();
  if (result_.stop_reason.empty()) result_.stop_reason = "budget";
  return result_;
}

}  // namespace jump::planner
