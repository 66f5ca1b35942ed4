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

}  // namespace

BuildReport buildLibrary(const LibrarySpec& spec, const BuildOptions& opt, const TaskPlanner& planner) {
  const auto t0 = std::chrono::steady_clock::now();
  const double cpu0 = processCpuSeconds();
  const std::string started = utcNow();
  if (opt.out_dir.empty()) throw std::invalid_argument("library: an output directory is required");
  if (opt.threads < 1) throw std::invalid_argument("library: threads must be >= 1");
  if (opt.shard_count < 1 || opt.shard_index < 0 || opt.shard_index >= opt.shard_count)
    throw std::invalid_argument("library: bad shard");
  if (!(opt.budget_scale > 0)) throw std::invalid_argument("library: budget scale must be > 0");
  fs::create_directories(opt.out_dir + "/tasks");
  const DirectoryLock lock(opt.out_dir);
  removeStaleTemporaries(opt.out_dir);
  const std::string robot = loadRobotModel(spec.robot_path).name;

  // This shard's tasks; finished ones (record present, matching, trajectory verified) are skipped.
  BuildReport report;
  BuildState st;
  std::vector<const LibraryTaskSpec*> todo;
  for (size_t i = 0; i < spec.tasks.size(); ++i) {
    if (static_cast<int>(i % static_cast<size_t>(opt.shard_count)) != opt.shard_index) continue;
    const LibraryTaskSpec& t = spec.tasks[i];
    ++report.shard_tasks;
    LibraryEntry e;
    std::string why;
    const bool finished = readFinishedTask(opt.out_dir, t, scaledBudget(t.budget, opt.budget_scale), &e, &why);
    if (finished && !e.feasible && opt.retry_infeasible) why = "retrying an infeasible task";
    if (finished && (e.feasible || !opt.retry_infeasible)) {
      (e.feasible ? st.feasible : st.infeasible)++;
      st.finished.emplace(t.id, std::move(e));
      ++report.resumed;
    } else {
      if (why != "no record" && why != "retrying an infeasible task" && opt.progress) std::fprintf(opt.progress, "library: replanning %s: %s\n", t.id.c_str(), why.c_str());
      todo.push_back(&t);
    }
  }
  // Resumed entries are indexed at once (the index may be missing or older than the records). A rerun that
  // changes nothing still rewrites index.yaml (same content).
  if (!todo.empty()) {
    std::error_code ignored;
    fs::remove(opt.out_dir + "/index.yaml", ignored);  // no longer complete
  }
  writeIndex(opt.out_dir, robot, st.finished, todo.empty());

  // Parallel across tasks; spare threads go to each task's population evaluation. Results do not depend on
  // the split (the planner is deterministic in its seed).
  const int workers = static_cast<int>(std::min<size_t>(static_cast<size_t>(opt.threads), std::max<size_t>(todo.size(), 1)));
  const int per_task_threads = std::max(1, opt.threads / workers);
  ProgressBar bar(opt.progress, static_cast<long>(todo.size()), report.resumed);
  std::atomic<size_t> next{0};
  auto worker = [&]() {
    for (;;) {
      {
        std::lock_guard<std::mutex> lock(st.mu);
        if (st.stop) return;
        ++st.running;
      }
      const size_t k = next++;
      if (k >= todo.size()) {
        std::lock_guard<std::mutex> lock(st.mu);
        --st.running;
        st.cv.notify_all();
        return;
      }
      const LibraryTaskSpec& t = *todo[k];
      const long budget = scaledBudget(t.budget, opt.budget_scale);
      std::string label;
      bool ok = false;
      LibraryEntry entry;
      try {
        TaskPlanOutcome out = planner(t, budget, per_task_threads);
        entry = std::move(out.entry);
        entry.id = t.id;
        entry.task = t.task;
        entry.seed = t.seed;
        if (entry.feasible) {
          if (out.trajectory.frames.empty()) throw std::runtime_error("planner reported feasible but gave no frames");
          entry.file = trajectoryFileName(t.id);
          writeTrajectory(opt.out_dir + "/" + entry.file, out.trajectory);  // atomic, before the record
        } else {
          entry.file = recordFileName(t.id);
        }
        writeTaskRecord(opt.out_dir, entry, t, budget, spec.name);  // atomic: the task is now finished
        char buf[160];
        if (entry.feasible) std::snprintf(buf, sizeof buf, "%s %.1f J", t.id.c_str(), entry.optimal_energy_cost);
        else std::snprintf(buf, sizeof buf, "%s infeasible (%zu group(s) violated)", t.id.c_str(), entry.violated.size());
        label = buf;
        ok = true;
      } catch (const std::exception& ex) {
        label = t.id + " FAILED: " + ex.what();
      }
      std::lock_guard<std::mutex> lock(st.mu);
      --st.running;
      if (ok) {
        (entry.feasible ? st.feasible : st.infeasible)++;
        st.finished[t.id] = std::move(entry);
        ++st.planned;
        try {
          writeIndex(opt.out_dir, robot, st.finished, false);
        } catch (const std::exception& ex) {
          st.errors.push_back(std::string("index: ") + ex.what());
        }
        if (opt.stop_after >= 0 && st.planned >= opt.stop_after) st.stop = true;
      } else {
        st.errors.push_back(label);
      }
      bar.taskDone(st.planned + static_cast<long>(st.errors.size()), st.feasible, st.infeasible, label);
      st.cv.notify_all();
    }
  };
  std::vector<std::thread> pool;
  for (int w = 0; w < workers && !todo.empty(); ++w) pool.emplace_back(worker);
  {
    // Redraw the bar once a second (terminal only) until the workers are done.
    std::unique_lock<std::mutex> lock(st.mu);
    while (!(next.load() >= todo.size() && st.running == 0) && !(st.stop && st.running == 0)) {
      st.cv.wait_for(lock, std::chrono::seconds(1));
      bar.tick(st.planned + static_cast<long>(st.errors.size()), st.feasible, st.infeasible);
    }
  }
  for (auto& th : pool) th.join();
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
