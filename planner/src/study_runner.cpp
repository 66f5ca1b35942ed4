// The solver-study run matrix: a pool of workers taking runs in a fixed order, results stored by index.
#include "jump_planner/study_runner.h"

#include <atomic>
#include <map>
#include <mutex>
#include <stdexcept>
#include <thread>

#include <time.h>

namespace jump::planner {

namespace {
double threadCpuSeconds() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}
}  // namespace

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

std::vector<StudyRun> runStudy(const StudyPlan& plan, const StudyProblemFactory& makeProblem,
                               const StudyOptimizerFactory& makeOptimizer, const StudyRunDone& onRunDone) {
  if (plan.tasks.empty() || plan.arms.empty() || plan.seeds < 1)
    throw std::invalid_argument("study: need at least one task, arm and seed");
  if (plan.budget < 1) throw std::invalid_argument("study: budget must be >= 1 evaluation");
  for (const auto& a : plan.arms)
    if (!makeOptimizer(a.solver)) throw std::invalid_argument("study: unknown solver '" + a.solver + "'");

  // One problem per (task, mode), shared by every run on it (built before any run: a bad mode fails here).
  std::map<std::pair<size_t, std::string>, std::unique_ptr<Problem>> problems;
  for (size_t t = 0; t < plan.tasks.size(); ++t)
    for (const auto& a : plan.arms)
      if (!problems.count({t, a.mode})) problems[{t, a.mode}] = makeProblem(plan.tasks[t], a.mode);

  // Run order: task, arm, seed.
  struct Job {
    size_t task, arm;
    uint64_t seed;
  };
  std::vector<Job> jobs;
  for (size_t t = 0; t < plan.tasks.size(); ++t)
    for (size_t a = 0; a < plan.arms.size(); ++a)
      for (int k = 0; k < plan.seeds; ++k) jobs.push_back({t, a, plan.first_seed + static_cast<uint64_t>(k)});

  std::vector<StudyRun> runs(jobs.size());
  std::atomic<size_t> next{0};
  std::mutex done_mutex;
  size_t done = 0;
  auto worker = [&] {
    for (size_t i = next++; i < jobs.size(); i = next++) {
      const Job& job = jobs[i];
      StudyRun& run = runs[i];
      run.task = plan.tasks[job.task].name;
      run.family = familyName(plan.tasks[job.task].task.family);
      run.solver = plan.arms[job.arm].solver;
      run.mode = plan.arms[job.arm].mode;
      run.seed = job.seed;
      OptimizerSettings settings;
      settings.max_evaluations = plan.budget;
      settings.seed = job.seed;
      settings.threads = 1;  // parallel over runs, not within one
      const double cpu0 = threadCpuSeconds();
      try {
        run.result = makeOptimizer(run.solver)->minimize(*problems.at({job.task, run.mode}), settings);
      } catch (const std::exception& e) {
        run.result = OptimizerResult{};
        run.result.stop_reason = std::string("error: ") + e.what();
      }
      run.cpu_seconds = threadCpuSeconds() - cpu0;
      std::lock_guard<std::mutex> lock(done_mutex);
      ++done;
      if (onRunDone) onRunDone(run, done, jobs.size());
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
