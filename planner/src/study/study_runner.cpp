// The solver-study run matrix: a pool of workers taking runs in a fixed order, results stored by index.
#include "jump_planner/study_runner.h"

#include <atomic>
#include <chrono>
#include <limits>
#include <map>
#include <mutex>
#include <stdexcept>
#include <thread>

#include <time.h>

#include "jump_planner/plan.h"

namespace jump::planner {

namespace {
double threadCpuSeconds() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}
}  // namespace

// Forwards to the shared problem and watches the run's best-so-far: on each improvement (by the
// problem's fitness) it applies the final check until one passes. One per run; serialised by a mutex
// (the study runs every optimizer single-threaded, so the evaluation order is the optimizer's own).
class FinalCheckWatch final : public Problem {
 public:
  FinalCheckWatch(const Problem& inner, const StudyFinalCheck& check)
      : inner_(inner), check_(check), start_(std::chrono::steady_clock::now()) {}
  int dimension() const override { return inner_.dimension(); }
  const std::vector<double>& lowerBounds() const override { return inner_.lowerBounds(); }
  const std::vector<double>& upperBounds() const override { return inner_.upperBounds(); }
  std::string name() const override { return inner_.name(); }
  Evaluation evaluate(const double* x) const override {
    const Evaluation e = inner_.evaluate(x);
    std::lock_guard<std::mutex> lock(mutex_);
    ++evaluations_;
    if (first_pass_ < 0 && e.fitness < best_) {
      best_ = e.fitness;
      double energy = 0;
      const auto pass = check_(inner_, x, &energy);
      if (pass && *pass) {
        first_pass_ = evaluations_;
        first_pass_seconds_ = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
      }
    }
    return e;
  }
  long firstPass() const { return first_pass_; }
  double firstPassSeconds() const { return first_pass_seconds_; }

 private:
  const Problem& inner_;
  const StudyFinalCheck& check_;
  std::chrono::steady_clock::time_point start_;
  mutable std::mutex mutex_;
  mutable long evaluations_ = 0;
  mutable double best_ = std::numeric_limits<double>::infinity();
  mutable long first_pass_ = -1;
  mutable double first_pass_seconds_ = -1;
};

bool StudyRun::notApplicable() const { return result.stop_reason.rfind("not applicable", 0) == 0; }

std::vector<StudyArm> crossArms(const std::vector<std::string>& solvers, const std::vector<std::string>& modes) {
  std::vector<StudyArm> arms;
  for (const auto& s : solvers)
    for (const auto& m : modes) arms.push_back({s, m});
  return arms;
}

StudyArm parseArm(const std::string& text, const std::string& default_mode) {
  const auto colon = text.find(':');
  if (colon == std::string::npos) return {text, default_mode};
  return {text.substr(0, colon), text.substr(colon + 1)};
}

namespace {

// One run of the study: which task, arm and seed.
struct StudyJob {
  size_t task, arm;
  uint64_t seed;
};

void checkPlan(const StudyPlan& plan, const StudyOptimizerFactory& makeOptimizer) {
  if (plan.tasks.empty() || plan.arms.empty() || plan.seeds < 1)
    throw std::invalid_argument("study: need at least one task, arm and seed");
  if (plan.budget < 1) throw std::invalid_argument("study: budget must be >= 1 evaluation");
  for (const auto& a : plan.arms)
    if (!makeOptimizer(a.solver)) throw std::invalid_argument("study: unknown solver '" + a.solver + "'");
}

// Run order: seed, task, arm - an interrupted study has every task and arm on its first seeds. This shard's
// runs, without those plan.skip names.
std::vector<StudyJob> studyJobs(const StudyPlan& plan) {
  if (plan.shard_count < 1 || plan.shard_index < 0 || plan.shard_index >= plan.shard_count)
    throw std::invalid_argument("study: shard " + std::to_string(plan.shard_index) + " of " +
                                std::to_string(plan.shard_count) + " does not exist");
  std::vector<StudyJob> jobs;
  size_t index = 0;
  for (int k = 0; k < plan.seeds; ++k)
    for (size_t t = 0; t < plan.tasks.size(); ++t)
      for (size_t a = 0; a < plan.arms.size(); ++a, ++index) {
        const StudyJob job{t, a, plan.first_seed + static_cast<uint64_t>(k)};
        if (static_cast<int>(index % static_cast<size_t>(plan.shard_count)) != plan.shard_index) continue;
        if (plan.skip && plan.skip(plan.tasks[t].name, plan.arms[a], job.seed)) continue;
        jobs.push_back(job);
      }
  return jobs;
}

// The final check of the design planJump would return (chooseFinalDesign: best_x, else the newest passing
// trail entry), and when the watch first saw a passing best-so-far.
void finalCheckOfRun(const Problem& shared, const StudyFinalCheck& check, const FinalCheckWatch& watch,
                     StudyRun* run) {
  double energy = 0, best_energy = 0;
  bool checkable = true, first = true;
  const FinalDesignChoice choice = chooseFinalDesign(run->result, [&](const double* x) {
    const auto pass = check(shared, x, &energy);
    if (!pass) checkable = false;
    if (first) best_energy = energy;
    first = false;
    return pass && *pass;
  });
  if (!checkable) return;
  run->final_feasible = choice.passed ? 1 : 0;
  run->final_energy_j = choice.passed ? energy : best_energy;
  run->evals_to_first_final_feasible = watch.firstPass();
  run->seconds_to_first_final_feasible = watch.firstPassSeconds();
}

// One optimiser run on the shared problem, single-threaded, its CPU time measured on this thread.
void runJob(const StudyPlan& plan, const StudyJob& job, const Problem& shared,
            const StudyOptimizerFactory& makeOptimizer, const StudyFinalCheck& check, StudyRun* run) {
  run->task = plan.tasks[job.task].name;
  run->family = familyName(plan.tasks[job.task].task.family);
  run->solver = plan.arms[job.arm].solver;
  run->mode = plan.arms[job.arm].mode;
  run->seed = job.seed;
  OptimizerSettings settings;
  settings.max_evaluations = plan.budget;
  settings.seed = job.seed;
  settings.threads = 1;  // parallel over runs, not within one
  run->dimension = shared.dimension();
  std::unique_ptr<FinalCheckWatch> watch;
  if (check) watch = std::make_unique<FinalCheckWatch>(shared, check);
  const double cpu0 = threadCpuSeconds();
  try {
    run->result = makeOptimizer(run->solver)->minimize(watch ? static_cast<const Problem&>(*watch) : shared, settings);
  } catch (const std::exception& e) {
    run->result = OptimizerResult{};
    run->result.stop_reason = std::string("error: ") + e.what();
  }
  run->cpu_seconds = threadCpuSeconds() - cpu0;
  if (watch && !run->result.best_x.empty()) finalCheckOfRun(shared, check, *watch, run);
}

}  // namespace

std::vector<StudyRun> runStudy(const StudyPlan& plan, const StudyProblemFactory& makeProblem,
                               const StudyOptimizerFactory& makeOptimizer, const StudyRunDone& onRunDone,
                               const StudyFinalCheck& check) {
  checkPlan(plan, makeOptimizer);
  // One problem per (task, mode), shared by every run on it (built before any run: a bad mode fails here).
  std::map<std::pair<size_t, std::string>, std::unique_ptr<Problem>> problems;
  for (size_t t = 0; t < plan.tasks.size(); ++t)
    for (const auto& a : plan.arms)
      if (!problems.count({t, a.mode})) problems[{t, a.mode}] = makeProblem(plan.tasks[t], a.mode);
  const std::vector<StudyJob> jobs = studyJobs(plan);

  std::vector<StudyRun> runs(jobs.size());
  std::atomic<size_t> next{0};
  std::mutex done_mutex;
  size_t done = 0;
  auto worker = [&] {
    for (size_t i = next++; i < jobs.size(); i = next++) {
      const StudyJob& job = jobs[i];
      runJob(plan, job, *problems.at({job.task, plan.arms[job.arm].mode}), makeOptimizer, check, &runs[i]);
      std::lock_guard<std::mutex> lock(done_mutex);
      ++done;
      if (onRunDone) onRunDone(runs[i], done, jobs.size());
    }
  };
  const int workers = std::max(1, std::min<int>(plan.workers, static_cast<int>(jobs.size())));
  std::vector<std::thread> pool;
  for (int w = 1; w < workers; ++w) pool.emplace_back(worker);
  worker();
  for (auto& th : pool) th.join();
  return runs;
}

}  // namespace jump::planner
