// Library build: resume check, parallel planning of the shard's tasks, atomic per-task files, the index
// rewritten (atomically) after every finished task so it only ever names complete entries.
#include "jump_planner/library_builder.h"

#include <algorithm>
#include <cerrno>
#include <cstdlib>
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <map>
#include <mutex>
#include <stdexcept>
#include <thread>

#include <fcntl.h>
#include <signal.h>
#include <sys/file.h>
#include <sys/resource.h>
#include <unistd.h>

#include "jump/robot_model.h"
#include "jump_planner/library_progress.h"

namespace jump::planner {
namespace fs = std::filesystem;

void parseShard(const std::string& text, int* index, int* count) {
  const size_t slash = text.find('/');
  size_t used_k = 0, used_n = 0;
  int k = 0, n = 0;
  try {
    if (slash == std::string::npos) throw std::invalid_argument("");
    k = std::stoi(text.substr(0, slash), &used_k);
    n = std::stoi(text.substr(slash + 1), &used_n);
  } catch (const std::exception&) {
    throw std::invalid_argument("--shard wants K/N (e.g. 2/8), got '" + text + "'");
  }
  if (used_k != slash || used_n != text.size() - slash - 1 || n < 1 || k < 1 || k > n)
    throw std::invalid_argument("--shard wants K/N with 1 <= K <= N, got '" + text + "'");
  *index = k - 1;
  *count = n;
}

namespace {

long scaledBudget(long budget, double scale) { return std::max(1L, std::lround(static_cast<double>(budget) * scale)); }

// Shared state of one build, guarded by `mu`.
struct BuildState {
  std::mutex mu;
  std::condition_variable cv;
  std::map<std::string, LibraryEntry> finished;  // id -> entry, every finished task of the shard
  long planned = 0, feasible = 0, infeasible = 0, running = 0;
  std::vector<std::string> errors;
  bool stop = false;
};

// index.partial.yaml while the shard is incomplete (rewritten after every finished task), index.yaml once
// every task of the shard is finished; so "index.yaml exists" means "the build is complete".
void writeIndex(const std::string& dir, const std::string& robot, const std::map<std::string, LibraryEntry>& finished,
                bool complete) {
  LibraryIndex index;
  index.robot = robot;
  index.entries.reserve(finished.size());
  for (const auto& kv : finished) index.entries.push_back(kv.second);
  index.sortByEnergy();
  if (!complete) {
    writeLibraryIndex(dir + "/" + kPartialIndexName, index);
    return;
  }
  writeLibraryIndex(dir + "/index.yaml", index);
  std::error_code ignored;
  fs::remove(dir + "/" + kPartialIndexName, ignored);
}

// Holds an exclusive lock on DIR/.build.lock for the build's lifetime: two builders on one directory would
// plan the same tasks twice and race on the index.
class DirectoryLock {
 public:
  explicit DirectoryLock(const std::string& dir) {
    const std::string path = dir + "/.build.lock";
    fd_ = ::open(path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
    if (fd_ < 0) throw std::runtime_error("cannot open " + path);
    if (::flock(fd_, LOCK_EX | LOCK_NB) != 0) {
      ::close(fd_);
      throw std::runtime_error("another jump_planner library is building into " + dir + " (" + path + " is locked)");
    }
  }
  ~DirectoryLock() { ::close(fd_); }  // closing releases the lock
  DirectoryLock(const DirectoryLock&) = delete;
  DirectoryLock& operator=(const DirectoryLock&) = delete;

 private:
  int fd_ = -1;
};

// Temporary files a killed writer left behind ("<name>.tmp.<pid>" of writeFileAtomically), removed when
// their process is gone. They are never indexed; this only tidies the directory.
void removeStaleTemporaries(const std::string& dir) {
  for (const std::string& d : {dir, dir + "/tasks"}) {
    std::error_code ec;
    for (const auto& f : fs::directory_iterator(d, ec)) {
      const std::string name = f.path().filename().string();
      const size_t at = name.rfind(".tmp.");
      if (at == std::string::npos) continue;
      char* end = nullptr;
      const long pid = std::strtol(name.c_str() + at + 5, &end, 10);
      if (pid <= 0 || *end != '\0') continue;
      if (::kill(static_cast<pid_t>(pid), 0) != 0 && errno == ESRCH) fs::remove(f.path(), ec);
    }
  }
}

double processCpuSeconds() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return static_cast<double>(u.ru_utime.tv_sec + u.ru_stime.tv_sec) +
         1e-6 * static_cast<double>(u.ru_utime.tv_usec + u.ru_stime.tv_usec);
}

std::string utcNow() {
  const std::time_t now = std::time(nullptr);
  std::tm tm{};
  gmtime_r(&now, &tm);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", &tm);
  return buf;
}

// One line per build run (see kBuildLogName). O_APPEND: shards of one directory never interleave a line.
void appendBuildLog(const BuildOptions& opt, const std::string& started, const BuildReport& r) {
  const std::string path = opt.out_dir + "/" + kBuildLogName;
  const bool fresh = !fs::exists(path);
  char line[256];
  const int n = std::snprintf(line, sizeof line, "%s%s,%d/%d,%ld,%ld,%ld,%.1f,%.1f,%d\n",
                              fresh ? "started_utc,shard,planned,feasible_in_index,resumed,wall_s,cpu_s,threads\n" : "",
                              started.c_str(), opt.shard_index + 1, opt.shard_count, r.planned, r.feasible, r.resumed,
                              r.seconds, r.cpu_seconds, opt.threads);
  const int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_APPEND, 0644);
  if (fd < 0) return;  // the log is a measurement aid; the library itself is complete without it
  [[maybe_unused]] const ssize_t written = ::write(fd, line, static_cast<size_t>(n));  // best effort, as above
  ::close(fd);
}

void checkOptions(const BuildOptions& opt) {
  if (opt.out_dir.empty()) throw std::invalid_argument("library: an output directory is required");
  if (opt.threads < 1) throw std::invalid_argument("library: threads must be >= 1");
  if (opt.shard_count < 1 || opt.shard_index < 0 || opt.shard_index >= opt.shard_count)
    throw std::invalid_argument("library: bad shard");
  if (!(opt.budget_scale > 0)) throw std::invalid_argument("library: budget scale must be > 0");
}

// This shard's tasks still to plan; finished ones (record present, matching, trajectory verified) go into
// `st` as resumed.
std::vector<const LibraryTaskSpec*> tasksToPlan(const LibrarySpec& spec, const BuildOptions& opt, BuildReport* report,
                                                BuildState* st) {
  std::vector<const LibraryTaskSpec*> todo;
  for (size_t i = 0; i < spec.tasks.size(); ++i) {
    if (static_cast<int>(i % static_cast<size_t>(opt.shard_count)) != opt.shard_index) continue;
    const LibraryTaskSpec& t = spec.tasks[i];
    ++report->shard_tasks;
    LibraryEntry e;
    std::string why;
    const bool finished = readFinishedTask(opt.out_dir, t, scaledBudget(t.budget, opt.budget_scale), &e, &why);
    if (finished && !e.feasible && opt.retry_infeasible) why = "retrying an infeasible task";
    if (finished && (e.feasible || !opt.retry_infeasible)) {
      (e.feasible ? st->feasible : st->infeasible)++;
      st->finished.emplace(t.id, std::move(e));
      ++report->resumed;
    } else {
      if (why != "no record" && why != "retrying an infeasible task" && opt.progress) std::fprintf(opt.progress, "library: replanning %s: %s\n", t.id.c_str(), why.c_str());
      todo.push_back(&t);
    }
  }
  return todo;
}

// Plans one task and writes its trajectory (feasible) and record, each atomically, the record last: once it
// exists the task is finished. Returns the progress label; throws when the task failed.
std::string planTask(const LibrarySpec& spec, const BuildOptions& opt, const TaskPlanner& planner,
                     const LibraryTaskSpec& t, int threads, LibraryEntry* entry) {
  const long budget = scaledBudget(t.budget, opt.budget_scale);
  // The task's own seed first; an infeasible search is restarted from the spec's further seeds.
  LibraryTaskSpec attempt = t;
  TaskPlanOutcome out = planner(attempt, budget, threads);
  for (int k = 1; k <= spec.restarts && !out.entry.feasible; ++k) {
    attempt.seed = restartSeed(t.seed, k);
    out = planner(attempt, budget, threads);
  }
  *entry = std::move(out.entry);
  entry->id = t.id;
  entry->task = t.task;
  entry->seed = attempt.seed;  // the seed whose search gave this plan: `jump_planner plan --seed` reproduces it
  if (entry->feasible) {
    if (out.trajectory.frames.empty()) throw std::runtime_error("planner reported feasible but gave no frames");
    entry->file = trajectoryFileName(t.id);
    writeTrajectory(opt.out_dir + "/" + entry->file, out.trajectory);  // atomic, before the record
  } else {
    entry->file = recordFileName(t.id);
  }
  writeTaskRecord(opt.out_dir, *entry, t, budget, spec.name);  // atomic: the task is now finished
  char buf[160];
  if (entry->feasible) std::snprintf(buf, sizeof buf, "%s %.1f J", t.id.c_str(), entry->optimal_energy_cost);
  else std::snprintf(buf, sizeof buf, "%s infeasible (%zu group(s) violated)", t.id.c_str(), entry->violated.size());
  return buf;
}

// The workers share the task list: each takes the next task until none is left or the build stops.
class TaskPool {
 public:
  TaskPool(const LibrarySpec& spec, const BuildOptions& opt, const TaskPlanner& planner,
           const std::vector<const LibraryTaskSpec*>& todo, const std::string& robot, BuildState* st,
           ProgressBar* bar)
      : spec_(spec), opt_(opt), planner_(planner), todo_(todo), robot_(robot), st_(*st), bar_(*bar) {}

  // Parallel across tasks; spare threads go to each task's population evaluation. Results do not depend on
  // the split (the planner is deterministic in its seed).
  void run() {
    const int workers =
        static_cast<int>(std::min<size_t>(static_cast<size_t>(opt_.threads), std::max<size_t>(todo_.size(), 1)));
    per_task_threads_ = std::max(1, opt_.threads / workers);
    std::vector<std::thread> pool;
    for (int w = 0; w < workers && !todo_.empty(); ++w) pool.emplace_back([this] { work(); });
    {
      // Redraw the bar once a second (terminal only) until the workers are done.
      std::unique_lock<std::mutex> lock(st_.mu);
      while (!(next_.load() >= todo_.size() && st_.running == 0) && !(st_.stop && st_.running == 0)) {
        st_.cv.wait_for(lock, std::chrono::seconds(1));
        bar_.tick(st_.planned + static_cast<long>(st_.errors.size()), st_.feasible, st_.infeasible);
      }
    }
    for (auto& th : pool) th.join();
  }

 private:
  void work() {
    for (;;) {
      {
        std::lock_guard<std::mutex> lock(st_.mu);
        if (st_.stop) return;
        ++st_.running;
      }
      const size_t k = next_++;
      if (k >= todo_.size()) {
        std::lock_guard<std::mutex> lock(st_.mu);
        --st_.running;
        st_.cv.notify_all();
        return;
      }
      const LibraryTaskSpec& t = *todo_[k];
      std::string label;
      bool ok = false;
      LibraryEntry entry;
      try {
        label = planTask(spec_, opt_, planner_, t, per_task_threads_, &entry);
        ok = true;
      } catch (const std::exception& ex) {
        label = t.id + " FAILED: " + ex.what();
      }
      finished(t, ok, std::move(entry), label);
    }
  }

  // Counts a finished task and rewrites the partial index.
  void finished(const LibraryTaskSpec& t, bool ok, LibraryEntry entry, const std::string& label) {
    std::lock_guard<std::mutex> lock(st_.mu);
    --st_.running;
    if (ok) {
      (entry.feasible ? st_.feasible : st_.infeasible)++;
      st_.finished[t.id] = std::move(entry);
      ++st_.planned;
      try {
        writeIndex(opt_.out_dir, robot_, st_.finished, false);
      } catch (const std::exception& ex) {
        st_.errors.push_back(std::string("index: ") + ex.what());
      }
      if (opt_.stop_after >= 0 && st_.planned >= opt_.stop_after) st_.stop = true;
    } else {
      st_.errors.push_back(label);
    }
    bar_.taskDone(st_.planned + static_cast<long>(st_.errors.size()), st_.feasible, st_.infeasible, label);
    st_.cv.notify_all();
  }

  const LibrarySpec& spec_;
  const BuildOptions& opt_;
  const TaskPlanner& planner_;
  const std::vector<const LibraryTaskSpec*>& todo_;
  const std::string& robot_;
  BuildState& st_;
  ProgressBar& bar_;
  int per_task_threads_ = 1;
  std::atomic<size_t> next_{0};
};

}  // namespace

BuildReport buildLibrary(const LibrarySpec& spec, const BuildOptions& opt, const TaskPlanner& planner) {
  const auto t0 = std::chrono::steady_clock::now();
  const double cpu0 = processCpuSeconds();
  const std::string started = utcNow();
  checkOptions(opt);
  fs::create_directories(opt.out_dir + "/tasks");
  const DirectoryLock lock(opt.out_dir);
  removeStaleTemporaries(opt.out_dir);
  const std::string robot = loadRobotModel(spec.robot_path).name;

  BuildReport report;
  BuildState st;
  const std::vector<const LibraryTaskSpec*> todo = tasksToPlan(spec, opt, &report, &st);
  // Resumed entries are indexed at once (the index may be missing or older than the records). A rerun that
  // changes nothing still rewrites index.yaml (same content).
  if (!todo.empty()) {
    std::error_code ignored;
    fs::remove(opt.out_dir + "/index.yaml", ignored);  // no longer complete
  }
  writeIndex(opt.out_dir, robot, st.finished, todo.empty());

  ProgressBar bar(opt.progress, static_cast<long>(todo.size()), report.resumed);
  TaskPool(spec, opt, planner, todo, robot, &st, &bar).run();
  bar.finish(st.planned + static_cast<long>(st.errors.size()), st.feasible, st.infeasible);

  report.planned = st.planned;
  report.feasible = st.feasible;
  report.infeasible = st.infeasible;
  report.errors = st.errors;
  report.stopped_early = st.stop;
  if (!todo.empty()) writeIndex(opt.out_dir, robot, st.finished, !st.stop && st.errors.empty());
  report.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  report.cpu_seconds = processCpuSeconds() - cpu0;
  appendBuildLog(opt, started, report);
  return report;
}

}  // namespace jump::planner
