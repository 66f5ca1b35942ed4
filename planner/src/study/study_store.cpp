// Resume, shard and merge support of the solver study (see study_store.h).
#include "jump_planner/study_store.h"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>
#include <tuple>

#include "jump/crc32.h"
#include "jump_planner/study_report.h"

namespace jump::planner {

namespace {

std::string readText(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::invalid_argument("cannot read " + path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// The complete lines of a file (a last line without '\n' was cut by a kill), header first.
std::vector<std::string> completeLines(const std::string& text) {
  std::vector<std::string> lines;
  size_t start = 0;
  for (size_t nl; (nl = text.find('\n', start)) != std::string::npos; start = nl + 1)
    lines.push_back(text.substr(start, nl - start));
  return lines;
}

// The key of a convergence row "task,solver,mode,seed,...": task names are plain identifiers in suites,
// a quoted one is unquoted here.
std::string convergenceKey(const std::string& row) {
  std::vector<std::string> f;
  std::string cur;
  bool quoted = false;
  for (char c : row) {
    if (c == '"') {
      quoted = !quoted;
    } else if (c == ',' && !quoted) {
      f.push_back(cur);
      cur.clear();
      if (f.size() == 4) break;
    } else {
      cur += c;
    }
  }
  if (f.size() < 4) return "";
  return f[0] + '|' + f[1] + '|' + f[2] + '|' + f[3];
}

std::string fileCrc(const std::string& path) {
  const std::string text = readText(path);
  char buf[16];
  std::snprintf(buf, sizeof buf, "%08x", crc32(reinterpret_cast<const uint8_t*>(text.data()), text.size()));
  return buf;
}

}  // namespace

std::string studyRunKey(const std::string& task, const std::string& solver, const std::string& mode, uint64_t seed) {
  return task + '|' + solver + '|' + mode + '|' + std::to_string(seed);
}

StoredStudy loadStoredStudy(const std::string& dir) {
  StoredStudy s;
  std::string runs_path = dir + "/runs.partial.csv", conv_path = dir + "/convergence.partial.csv";
  s.partial = std::filesystem::exists(runs_path);
  if (!s.partial) {
    runs_path = dir + "/runs.csv";
    conv_path = dir + "/convergence.csv";
  }
  if (!std::filesystem::exists(runs_path)) throw std::invalid_argument(dir + " holds no study (no runs.csv)");
  const std::vector<std::string> lines = completeLines(readText(runs_path));
  if (lines.empty()) throw std::invalid_argument(runs_path + ": no header");
  for (const auto& l : lines) s.runs_csv += l + '\n';
  s.runs = readRunsCsv(s.runs_csv);
  for (const auto& r : s.runs)
    if (!s.keys.insert(studyRunKey(r.task, r.solver, r.mode, r.seed)).second)
      throw std::invalid_argument(runs_path + ": run " + studyRunKey(r.task, r.solver, r.mode, r.seed) + " appears twice");
  s.convergence_csv = "task,solver,mode,seed,evaluations,best_fitness,best_tier,seconds\n";
  if (std::filesystem::exists(conv_path)) {
    const std::vector<std::string> rows = completeLines(readText(conv_path));
    for (size_t i = 1; i < rows.size(); ++i)
      if (s.keys.count(convergenceKey(rows[i]))) s.convergence_csv += rows[i] + '\n';
  }
  return s;
}

std::string studyMeta(long budget, const std::string& suite_file, const std::string& robot_file,
                      const std::string& planner_file) {
  std::ostringstream os;
  os << "budget " << budget << "\n"
     << "suite_crc32 " << fileCrc(suite_file) << "\n"
     << "robot_crc32 " << fileCrc(robot_file) << "\n"
     << "planner_crc32 " << fileCrc(planner_file) << "\n";
  return os.str();
}

void sortRunsInPlanOrder(const StudyPlan& plan, std::vector<StudyRun>* runs) {
  std::map<std::string, size_t> task_index, arm_index;
  for (size_t t = 0; t < plan.tasks.size(); ++t) task_index[plan.tasks[t].name] = t;
  for (size_t a = 0; a < plan.arms.size(); ++a) arm_index[plan.arms[a].solver + ':' + plan.arms[a].mode] = a;
  auto order = [&](const StudyRun& r) {
    const auto t = task_index.find(r.task);
    const auto a = arm_index.find(r.solver + ':' + r.mode);
    const size_t none = plan.tasks.size() + plan.arms.size();
    return std::make_tuple(r.seed, t == task_index.end() ? none : t->second, a == arm_index.end() ? none : a->second,
                           r.task, r.solver, r.mode);
  };
  std::stable_sort(runs->begin(), runs->end(), [&](const StudyRun& x, const StudyRun& y) { return order(x) < order(y); });
}

StoredStudy mergeStoredStudies(const std::vector<std::string>& dirs, std::string* meta) {
  if (dirs.empty()) throw std::invalid_argument("merge: no shard directory given");
  StoredStudy all;
  all.convergence_csv = "task,solver,mode,seed,evaluations,best_fitness,best_tier,seconds\n";
  std::vector<std::vector<StudyRun>> shards;
  for (size_t i = 0; i < dirs.size(); ++i) {
    const std::string& dir = dirs[i];
    if (std::filesystem::exists(dir + "/runs.partial.csv"))
      throw std::invalid_argument(dir + " is unfinished (runs.partial.csv): finish it with --resume first");
    const std::string m = readText(dir + "/study-meta.txt");
    if (i == 0) *meta = m;
    else if (m != *meta)
      throw std::invalid_argument(dir + "/study-meta.txt differs from " + dirs[0] + "'s (other budget or input files)");
    StoredStudy part = loadStoredStudy(dir);
    for (const auto& r : part.runs) {
      const std::string key = studyRunKey(r.task, r.solver, r.mode, r.seed);
      if (!all.keys.insert(key).second) throw std::invalid_argument(dir + ": run " + key + " is in another shard too");
    }
    shards.push_back(std::move(part.runs));
    all.convergence_csv += part.convergence_csv.substr(part.convergence_csv.find('\n') + 1);
  }
  // Shard k holds runs k, k + n, k + 2n, ... of the plan order (each shard's runs.csv is in that order):
  // taking one from each in turn restores it when the shards are given as 1/n .. n/n.
  for (size_t i = 0, left = 1; left; ++i) {
    left = 0;
    for (auto& shard : shards)
      if (i < shard.size()) {
        all.runs.push_back(std::move(shard[i]));
        ++left;
      }
  }
  all.runs_csv = runsCsv(all.runs);
  return all;
}

}  // namespace jump::planner
