// Per-task records of a library build (tasks/<id>.yaml): the task's index entry as a one-entry index plus
// the builder's own keys (spec, solver, budget, seed), so a rerun can tell a finished task from a stale one.
#include <yaml-cpp/yaml.h>

#include <fstream>
#include <sstream>

#include "jump/atomic_file.h"
#include "jump_planner/library_builder.h"

namespace jump::planner {
namespace {

bool sameObstacle(const Obstacle& a, const Obstacle& b) {
  return a.kind == b.kind && a.start == b.start && a.end == b.end && a.height == b.height;
}

bool sameTask(const JumpTask& a, const JumpTask& b) {
  if (a.family != b.family || a.distance != b.distance || a.rotation != b.rotation ||
      a.landing_height != b.landing_height || a.landing_surface_start != b.landing_surface_start ||
      a.num_obstacles != b.num_obstacles)
    return false;
  for (int i = 0; i < a.num_obstacles; ++i)
    if (!sameObstacle(a.obstacles[i], b.obstacles[i])) return false;
  return true;
}

bool readText(const std::string& path, std::string* text) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return false;
  std::stringstream ss;
  ss << in.rdbuf();
  *text = ss.str();
  return true;
}

}  // namespace

std::string trajectoryFileName(const std::string& id) { return id + ".traj"; }
std::string recordFileName(const std::string& id) { return "tasks/" + id + ".yaml"; }
std::string taskRecordPath(const std::string& dir, const std::string& id) { return dir + "/" + recordFileName(id); }

void writeTaskRecord(const std::string& dir, const LibraryEntry& entry, const LibraryTaskSpec& task, long budget,
                     const std::string& spec_name) {
  LibraryIndex one;
  one.robot = "";
  one.entries.push_back(entry);
  std::string text = encodeLibraryIndex(one);
  // Builder keys, appended as one more top-level map (readers of the index format ignore them).
  YAML::Emitter b;
  b << YAML::BeginMap << YAML::Key << "builder" << YAML::Value << YAML::BeginMap;
  b << YAML::Key << "spec" << YAML::Value << spec_name;
  b << YAML::Key << "solver" << YAML::Value << task.solver;
  b << YAML::Key << "budget" << YAML::Value << budget;
  b << YAML::Key << "seed" << YAML::Value << task.seed;
  b << YAML::EndMap << YAML::EndMap;
  text += std::string(b.c_str()) + "\n";
  writeFileAtomically(taskRecordPath(dir, entry.id), text.data(), text.size());
}

bool readFinishedTask(const std::string& dir, const LibraryTaskSpec& task, long budget, LibraryEntry* entry,
                      std::string* why) {
  std::string text;
  if (!readText(taskRecordPath(dir, task.id), &text)) {
    *why = "no record";
    return false;
  }
  try {
    IndexLoadReport report;
    LibraryIndex one = decodeLibraryIndex(text, &report);
    if (!report.errors.empty()) throw std::runtime_error(report.errors.front());
    if (one.entries.size() != 1) throw std::runtime_error("record must hold exactly one entry");
    const YAML::Node b = YAML::Load(text)["builder"];
    if (!b) throw std::runtime_error("record has no 'builder' keys");
    LibraryEntry& e = one.entries.front();
    if (e.id != task.id) throw std::runtime_error("record is for id '" + e.id + "'");
    if (!sameTask(e.task, task.task)) {
      *why = "stale record (the spec's task changed)";
      return false;
    }
    if (b["budget"].as<long>() != budget || b["seed"].as<uint64_t>() != task.seed ||
        b["solver"].as<std::string>() != task.solver) {
      *why = "stale record (budget, seed or solver changed)";
      return false;
    }
    if (e.feasible) readTrajectory(dir + "/" + e.file);  // throws unless it verifies (CRC, layout)
    *entry = std::move(e);
    return true;
  } catch (const std::exception& ex) {
    *why = std::string("unusable record: ") + ex.what();
    return false;
  }
}

}  // namespace jump::planner
