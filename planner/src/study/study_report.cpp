// Solver-study statistics and their CSV / markdown renderings.
#include "jump_planner/study_report.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>
#include <map>
#include <set>
#include <sstream>
#include <stdexcept>
#include <thread>

namespace jump::planner {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

double median(std::vector<double> v) {
  if (v.empty()) return kNaN;
  std::sort(v.begin(), v.end());
  const size_t n = v.size();
  if (n % 2) return v[n / 2];
  if (std::isinf(v[n / 2])) return kInf;
  return 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

std::string csvField(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string out = "\"";
  for (char c : s) out += (c == '"') ? std::string("\"\"") : std::string(1, c == '\n' ? ' ' : c);
  return out + "\"";
}

std::string num(double v, const char* fmt = "%.6g") {
  if (std::isnan(v)) return "";
  char buf[64];
  std::snprintf(buf, sizeof buf, fmt, v);
  return buf;
}

// Markdown cell of a figure: "-" for none, "never" for +inf.
std::string cell(double v, const char* fmt) {
  if (std::isnan(v)) return "-";
  if (std::isinf(v)) return "never";
  return num(v, fmt);
}

std::string mdEscape(std::string s) {
  std::replace(s.begin(), s.end(), '|', '/');
  return s;
}

}  // namespace

std::vector<ArmSummary> summarizeStudy(const std::vector<StudyRun>& runs) {
  // Arms in order of first appearance (the runner's task, mode, solver order).
  std::vector<ArmSummary> arms;
  std::map<std::tuple<std::string, std::string, std::string>, size_t> index;
  std::vector<std::vector<const StudyRun*>> members;
  for (const auto& r : runs) {
    const auto key = std::make_tuple(r.task, r.solver, r.mode);
    auto it = index.find(key);
    if (it == index.end()) {
      it = index.emplace(key, arms.size()).first;
      ArmSummary a;
      a.task = r.task, a.family = r.family, a.solver = r.solver, a.mode = r.mode;
      a.dimension = r.dimension;
      arms.push_back(a);
      members.emplace_back();
    }
    members[it->second].push_back(&r);
  }
  for (size_t i = 0; i < arms.size(); ++i) {
    ArmSummary& a = arms[i];
    std::vector<double> energies, evals_ff, secs_ff, evals_grid_ff, fitness, seconds, evaluations, cpu_per_eval;
    int refused = 0;
    std::set<std::string> notes;
    for (const StudyRun* r : members[i]) {
      ++a.runs;
      const OptimizerResult& res = r->result;
      if (r->notApplicable()) {
        ++refused;
        notes.insert(res.stop_reason);
        continue;
      }
      if (res.stop_reason.rfind("error", 0) == 0) notes.insert(res.stop_reason);
      const bool grid_feasible = !res.best_x.empty() && res.best.feasible;
      a.grid_feasible_runs += grid_feasible;
      const bool checked = r->final_feasible >= 0;
      a.final_checked_runs += checked;
      const bool feasible = checked ? r->final_feasible == 1 : grid_feasible;
      if (feasible) {
        ++a.feasible_runs;
        energies.push_back(checked ? r->final_energy_j : res.best.energy);
      }
      const long first = checked ? r->evals_to_first_final_feasible : res.evaluations_to_first_feasible;
      const double first_s = checked ? r->seconds_to_first_final_feasible : res.seconds_to_first_feasible;
      evals_ff.push_back(first >= 0 ? static_cast<double>(first) : kInf);
      secs_ff.push_back(first_s >= 0 ? first_s : kInf);
      evals_grid_ff.push_back(res.evaluations_to_first_feasible >= 0 ? static_cast<double>(res.evaluations_to_first_feasible)
                                                                     : kInf);
      fitness.push_back(res.best_x.empty() ? kInf : res.best.fitness);
      seconds.push_back(res.seconds);
      evaluations.push_back(static_cast<double>(res.evaluations));
      if (res.evaluations > 0) cpu_per_eval.push_back(r->cpu_seconds / static_cast<double>(res.evaluations));
    }
    a.not_applicable = refused == a.runs;
    for (const auto& n : notes) a.note += (a.note.empty() ? "" : "; ") + n;
    a.best_energy = energies.empty() ? kNaN : *std::min_element(energies.begin(), energies.end());
    a.median_energy = median(energies);
    a.median_evals_to_first_feasible = median(evals_ff);
    a.median_seconds_to_first_feasible = median(secs_ff);
    a.median_evals_to_first_grid_feasible = median(evals_grid_ff);
    a.median_best_fitness = median(fitness);
    a.median_seconds = median(seconds);
    a.median_evaluations = median(evaluations);
    a.median_cpu_us_per_evaluation = 1e6 * median(cpu_per_eval);
  }
  // Grouped by task (in order of each task's first run), arms within a task as they came: runs finish out of
  // order on parallel workers and a resumed study appends them, and the per-task tables need a task's arms together.
  std::map<std::string, size_t> task_rank;
  for (const auto& a : arms) task_rank.emplace(a.task, task_rank.size());
  std::stable_sort(arms.begin(), arms.end(),
                   [&](const ArmSummary& x, const ArmSummary& y) { return task_rank.at(x.task) < task_rank.at(y.task); });
  return arms;
}

std::string runsCsvHeader() {
  return "task,family,solver,mode,seed,feasible,best_fitness,best_energy_j,best_tier,evaluations,seconds,cpu_seconds,"
         "evals_to_first_feasible,seconds_to_first_feasible,final_feasible,final_energy_j,evals_to_first_final_feasible,"
         "seconds_to_first_final_feasible,dimension,stop_reason\n";
}

std::string runCsvLine(const StudyRun& r) {
  const OptimizerResult& res = r.result;
  const bool evaluated = !res.best_x.empty();
  const bool feasible = evaluated && res.best.feasible;
  std::ostringstream os;
  os << csvField(r.task) << ',' << r.family << ',' << r.solver << ',' << r.mode << ',' << r.seed << ','
     << (feasible ? 1 : 0) << ',' << (evaluated ? num(res.best.fitness, "%.10g") : "") << ','
     << (feasible ? num(res.best.energy, "%.6f") : "") << ',' << (evaluated ? std::to_string(res.best.worst_tier) : "")
     << ',' << res.evaluations << ',' << num(res.seconds, "%.4f") << ',' << num(r.cpu_seconds, "%.4f") << ','
     << res.evaluations_to_first_feasible << ','
     << (res.seconds_to_first_feasible >= 0 ? num(res.seconds_to_first_feasible, "%.4f") : "-1") << ','
     << r.final_feasible << ',' << (r.final_feasible == 1 ? num(r.final_energy_j, "%.6f") : "") << ','
     << r.evals_to_first_final_feasible << ','
     << (r.seconds_to_first_final_feasible >= 0 ? num(r.seconds_to_first_final_feasible, "%.4f") : "-1") << ','
     << r.dimension << ','
     << csvField(res.stop_reason) << '\n';
  return os.str();
}

std::string runsCsv(const std::vector<StudyRun>& runs) {
  std::string out = runsCsvHeader();
  for (const auto& r : runs) out += runCsvLine(r);
  return out;
}

namespace {
// Splits one CSV line (fields optionally quoted, "" inside quotes).
std::vector<std::string> splitCsvLine(const std::string& line) {
  std::vector<std::string> fields(1);
  bool quoted = false;
  for (size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (quoted) {
      if (c == '"' && i + 1 < line.size() && line[i + 1] == '"') {
        fields.back() += '"';
        ++i;
      } else if (c == '"') {
        quoted = false;
      } else {
        fields.back() += c;
      }
    } else if (c == '"') {
      quoted = true;
    } else if (c == ',') {
      fields.emplace_back();
    } else if (c != '\r') {
      fields.back() += c;
    }
  }
  return fields;
}
}  // namespace

std::vector<StudyRun> readRunsCsv(const std::string& text) {
  std::istringstream in(text);
  std::string line;
  if (!std::getline(in, line)) throw std::invalid_argument("runs CSV: empty");
  const std::vector<std::string> header = splitCsvLine(line);
  auto column = [&](const char* name) -> size_t {
    const auto it = std::find(header.begin(), header.end(), name);
    if (it == header.end()) throw std::invalid_argument(std::string("runs CSV: no column '") + name + "'");
    return static_cast<size_t>(it - header.begin());
  };
  const size_t c_task = column("task"), c_family = column("family"), c_solver = column("solver"), c_mode = column("mode"),
               c_seed = column("seed"), c_feasible = column("feasible"), c_fitness = column("best_fitness"),
               c_energy = column("best_energy_j"), c_tier = column("best_tier"), c_evals = column("evaluations"),
               c_seconds = column("seconds"), c_cpu = column("cpu_seconds"), c_ff = column("evals_to_first_feasible"),
               c_ffs = column("seconds_to_first_feasible"), c_final = column("final_feasible"),
               c_final_e = column("final_energy_j"), c_fff = column("evals_to_first_final_feasible"),
               c_fffs = column("seconds_to_first_final_feasible"), c_dim = column("dimension"),
               c_stop = column("stop_reason");
  std::vector<StudyRun> runs;
  int number = 1;
  while (std::getline(in, line)) {
    ++number;
    if (line.empty()) continue;
    const auto f = splitCsvLine(line);
    if (f.size() != header.size())
      throw std::invalid_argument("runs CSV line " + std::to_string(number) + ": " + std::to_string(f.size()) +
                                  " fields, header has " + std::to_string(header.size()));
    try {
      auto toD = [](const std::string& s) { return s.empty() ? 0.0 : std::stod(s); };
      StudyRun r;
      r.task = f[c_task], r.family = f[c_family], r.solver = f[c_solver], r.mode = f[c_mode];
      r.seed = std::stoull(f[c_seed]);
      OptimizerResult& res = r.result;
      res.evaluations = std::stol(f[c_evals]);
      if (!f[c_fitness].empty()) {
        res.best_x = {0.0};  // marks "evaluated"; the design itself is not in the CSV
        res.best.fitness = toD(f[c_fitness]);
        res.best.worst_tier = f[c_tier].empty() ? -1 : std::stoi(f[c_tier]);
      }
      res.best.feasible = f[c_feasible] == "1";
      res.best.energy = toD(f[c_energy]);
      res.seconds = toD(f[c_seconds]);
      r.cpu_seconds = toD(f[c_cpu]);
      res.evaluations_to_first_feasible = std::stol(f[c_ff]);
      res.seconds_to_first_feasible = toD(f[c_ffs]);
      r.final_feasible = std::stoi(f[c_final]);
      r.final_energy_j = toD(f[c_final_e]);
      r.evals_to_first_final_feasible = std::stol(f[c_fff]);
      r.seconds_to_first_final_feasible = toD(f[c_fffs]);
      res.stop_reason = f[c_stop];
      r.dimension = std::stoi(f[c_dim]);
      runs.push_back(std::move(r));
    } catch (const std::logic_error& e) {
      throw std::invalid_argument("runs CSV line " + std::to_string(number) + ": " + e.what());
    }
  }
  return runs;
}

std::string convergenceCsv(const std::vector<StudyRun>& runs) {
  std::ostringstream os;
  os << "task,solver,mode,seed,evaluations,best_fitness,best_tier,seconds\n";
  for (const auto& r : runs)
    for (const auto& p : r.result.history)
      os << csvField(r.task) << ',' << r.solver << ',' << r.mode << ',' << r.seed << ',' << p.evaluations << ','
         << num(p.best_fitness, "%.10g") << ',' << p.best_tier << ',' << num(p.seconds, "%.4f") << '\n';
  return os.str();
}

namespace {

using ArmKey = std::pair<std::string, std::string>;  // solver, mode

void writeReportHeader(std::ostringstream& os, const StudyReportHeader& h) {
  os << "# " << h.title << "\n\n";
  os << "- command: `" << h.command << "`\n";
  os << "- machine: " << h.machine << "\n";
  os << "- budget: " << h.budget << " evaluations per run, seeds per arm: " << h.seeds;
  if (h.workers > 0)
    os << ", parallel runs: " << h.workers << ", wall time: " << num(h.wall_seconds, "%.0f") << " s\n";
  else  // rewritten from a runs file (--summarize): the invocations' parallelism and wall time are not in it
    os << " (parallel runs and wall time: not in the runs file)\n";
  os << "- feasible: the best design passes the planner's final check on the 1 ms grid (what `jump_planner plan` "
        "reports); evaluations / seconds to 1st feasible: until the run's best-so-far first passed it. \"on opt. "
        "grid\": the optimised Problem's own verdict (coarse grid, limits tightened)\n";
  os << "- energies (of the final check) over the feasible runs; medians of evaluations / seconds to the first "
        "feasible design over all runs, a never-feasible run counting as never (so \"never\" when fewer than half "
        "the runs got feasible)\n\n";
}

// Overall: per solver and mode across tasks. Returns the arms in their order of first appearance.
std::vector<ArmKey> writeAllTasksTable(std::ostringstream& os, const std::vector<ArmSummary>& arms) {
  struct Total {
    int tasks = 0, tasks_solved = 0, runs = 0, feasible = 0, tasks_na = 0;
    bool na = true;
    std::string note;
  };
  std::vector<ArmKey> order;
  std::map<ArmKey, Total> totals;
  for (const auto& a : arms) {
    const auto key = std::make_pair(a.solver, a.mode);
    if (!totals.count(key)) order.push_back(key);
    Total& t = totals[key];
    ++t.tasks;
    t.tasks_solved += a.feasible_runs > 0;
    t.runs += a.runs;
    t.feasible += a.feasible_runs;
    t.na = t.na && a.not_applicable;
    t.tasks_na += a.not_applicable;
    if (a.not_applicable) t.note = a.note;
  }
  os << "## All tasks\n\n| solver | mode | tasks with a feasible run | feasible runs | note |\n|---|---|---|---|---|\n";
  for (const auto& key : order) {
    const Total& t = totals[key];
    if (t.na) {
      os << "| " << key.first << " | " << key.second << " | n/a | n/a | " << mdEscape(t.note) << " |\n";
      continue;
    }
    os << "| " << key.first << " | " << key.second << " | " << t.tasks_solved << "/" << t.tasks << " | " << t.feasible << "/"
       << t.runs << " (" << num(100.0 * t.feasible / std::max(1, t.runs), "%.0f") << "%) | "
       << (t.tasks_na ? "n/a on " + std::to_string(t.tasks_na) + " task(s): " + mdEscape(t.note) : "") << " |\n";
  }
  os << "\n";
  return order;
}

// Pivot: one row per arm, one column per task: feasible runs and median energy.
void writePivotTable(std::ostringstream& os, const std::vector<ArmSummary>& arms, const std::vector<ArmKey>& order) {
  std::vector<std::string> tasks;
  std::map<std::tuple<std::string, std::string, std::string>, const ArmSummary*> by_key;
  for (const auto& a : arms) {
    if (std::find(tasks.begin(), tasks.end(), a.task) == tasks.end()) tasks.push_back(a.task);
    by_key[{a.solver, a.mode, a.task}] = &a;
  }
  os << "## Feasible runs / median energy [J] per task\n\n| solver | mode |";
  for (const auto& t : tasks) os << " " << t << " |";
  os << "\n|---|---|";
  for (size_t i = 0; i < tasks.size(); ++i) os << "---|";
  os << "\n";
  for (const auto& key : order) {
    os << "| " << key.first << " | " << key.second << " |";
    for (const auto& t : tasks) {
      const auto it = by_key.find({key.first, key.second, t});
      if (it == by_key.end()) {
        os << " |";
      } else if (it->second->not_applicable) {
        os << " n/a |";
      } else {
        os << " " << it->second->feasible_runs << "/" << it->second->runs;
        if (it->second->feasible_runs) os << " · " << num(it->second->median_energy, "%.1f");
        os << " |";
      }
    }
    os << "\n";
  }
  os << "\n";
}

// One table per task, one row per arm.
void writeTaskTables(std::ostringstream& os, const std::vector<ArmSummary>& arms) {
  std::string task;
  for (const auto& a : arms) {
    if (a.task != task) {
      task = a.task;
      os << "## " << a.task << " (" << a.family << ", " << a.dimension << "-D design)\n\n"
         << "| solver | mode | feasible | best E [J] | median E [J] | median evals to 1st feasible | median s to 1st "
            "feasible | feasible on opt. grid | median evals to 1st feasible on opt. grid | median evals used | median wall s "
            "per run | CPU us per eval | note |\n"
         << "|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
    }
    if (a.not_applicable) {
      os << "| " << a.solver << " | " << a.mode << " | n/a | n/a | n/a | n/a | n/a | n/a | n/a | 0 | - | - | " << mdEscape(a.note) << " |\n";
      continue;
    }
    os << "| " << a.solver << " | " << a.mode << " | " << a.feasible_runs << "/" << a.runs << " | "
       << cell(a.best_energy, "%.2f") << " | " << cell(a.median_energy, "%.2f") << " | "
       << cell(a.median_evals_to_first_feasible, "%.0f") << " | " << cell(a.median_seconds_to_first_feasible, "%.3f")
       << " | " << a.grid_feasible_runs << "/" << a.runs << " | " << cell(a.median_evals_to_first_grid_feasible, "%.0f")
       << " | " << cell(a.median_evaluations, "%.0f") << " | " << cell(a.median_seconds, "%.2f") << " | "
       << cell(a.median_cpu_us_per_evaluation, "%.0f") << " | "
       << mdEscape(a.note) << " |\n";
    // Blank line after the last arm of a task is added by the next header or the end.
  }
  os << "\n";
}

}  // namespace

std::string studyMarkdown(const std::vector<ArmSummary>& arms, const StudyReportHeader& h) {
  std::ostringstream os;
  writeReportHeader(os, h);
  const std::vector<ArmKey> order = writeAllTasksTable(os, arms);
  writePivotTable(os, arms, order);
  writeTaskTables(os, arms);
  std::string s = os.str();
  // Separate task tables with a blank line.
  std::string out;
  out.reserve(s.size() + 64);
  for (size_t i = 0; i < s.size(); ++i) {
    if (s.compare(i, 4, "\n## ") == 0 && i > 0 && s[i - 1] != '\n') out += '\n';
    out += s[i];
  }
  return out;
}

std::string describeMachine() {
  std::string model = "unknown CPU";
  std::ifstream cpuinfo("/proc/cpuinfo");
  std::string line;
  while (std::getline(cpuinfo, line)) {
    if (line.rfind("model name", 0) == 0) {
      const auto colon = line.find(':');
      if (colon != std::string::npos) model = line.substr(line.find_first_not_of(" \t", colon + 1));
      break;
    }
  }
  return "nproc " + std::to_string(std::thread::hardware_concurrency()) + ", " + model;
}

}  // namespace jump::planner
