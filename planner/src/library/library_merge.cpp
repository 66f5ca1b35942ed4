// Merging library shards (a cluster job array's outputs) into one library: the shards' task records are
// the authority; every trajectory is verified before it is copied; the merged index is written last.
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "jump/atomic_file.h"
#include "jump_planner/library_builder.h"

namespace jump::planner {
namespace fs = std::filesystem;
namespace {

std::vector<uint8_t> readBytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error("cannot open " + path);
  return std::vector<uint8_t>((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

// Two records of one id agree when they describe the same planning run and the same result.
bool sameResult(const LibraryEntry& a, const LibraryEntry& b) {
  return a.feasible == b.feasible && a.seed == b.seed && a.solver == b.solver &&
         a.optimal_energy_cost == b.optimal_energy_cost && a.optimal_design == b.optimal_design &&
         a.task.family == b.task.family && a.task.distance == b.task.distance && a.task.rotation == b.task.rotation;
}

struct MergedTask {
  LibraryEntry entry;
  std::string record_text;
  std::vector<uint8_t> trajectory_bytes;  // empty for infeasible entries
  std::string from;
};

}  // namespace

LibraryIndex mergeLibraries(const std::vector<std::string>& shard_dirs, const std::string& out_dir,
                            std::vector<std::string>* errors) {
  if (shard_dirs.empty()) throw std::invalid_argument("merge: no shard directories given");
  std::map<std::string, MergedTask> merged;
  std::string robot;
  for (const std::string& dir : shard_dirs) {
    const fs::path tasks = fs::path(dir) / "tasks";
    if (!fs::is_directory(tasks)) {
      errors->push_back(dir + ": not a library directory (no tasks/)");
      continue;
    }
    // The shard's index gives the robot name; the records give the entries.
    try {
      IndexLoadReport ignored;
      const std::string complete = dir + "/index.yaml";
      const LibraryIndex idx =
          readLibraryIndex(fs::exists(complete) ? complete : dir + "/" + kPartialIndexName, &ignored);
      if (robot.empty()) robot = idx.robot;
      else if (!idx.robot.empty() && idx.robot != robot)
        errors->push_back(dir + ": planned for robot '" + idx.robot + "', not '" + robot + "'");
    } catch (const std::exception& ex) {
      errors->push_back(dir + ": " + ex.what() + " (records are still merged)");
    }
    std::vector<fs::path> records;
    for (const auto& f : fs::directory_iterator(tasks))
      if (f.is_regular_file() && f.path().extension() == ".yaml") records.push_back(f.path());
    std::sort(records.begin(), records.end());
    for (const fs::path& rec : records) {
      const std::string label = rec.string();
      try {
        MergedTask m;
        m.from = dir;
        const std::vector<uint8_t> raw = readBytes(rec.string());
        m.record_text.assign(raw.begin(), raw.end());
        IndexLoadReport report;
        LibraryIndex one = decodeLibraryIndex(m.record_text, &report);
        if (!report.errors.empty()) throw std::runtime_error(report.errors.front());
        if (one.entries.size() != 1) throw std::runtime_error("record must hold exactly one entry");
        m.entry = std::move(one.entries.front());
        if (rec.stem().string() != m.entry.id) throw std::runtime_error("record file name does not match id '" + m.entry.id + "'");
        if (m.entry.feasible) {
          m.trajectory_bytes = readBytes(dir + "/" + m.entry.file);
          decodeTrajectory(m.trajectory_bytes, dir + "/" + m.entry.file);  // verifies the CRC
        }
        auto it = merged.find(m.entry.id);
        if (it != merged.end()) {
          if (!sameResult(it->second.entry, m.entry))
            errors->push_back(label + ": conflicts with the entry of the same id from " + it->second.from + " (kept the first)");
          continue;
        }
        merged.emplace(m.entry.id, std::move(m));
      } catch (const std::exception& ex) {
        errors->push_back(label + ": " + ex.what());
      }
    }
  }
  // Write trajectories, then records, then the index: a crash leaves nothing half-indexed.
  fs::create_directories(fs::path(out_dir) / "tasks");
  LibraryIndex index;
  index.robot = robot;
  for (auto& kv : merged) {
    MergedTask& m = kv.second;
    if (m.entry.feasible)
      writeFileAtomically(out_dir + "/" + m.entry.file, m.trajectory_bytes.data(), m.trajectory_bytes.size());
    writeFileAtomically(taskRecordPath(out_dir, m.entry.id), m.record_text.data(), m.record_text.size());
    index.entries.push_back(m.entry);
  }
  index.sortByEnergy();
  writeLibraryIndex(out_dir + "/index.yaml", index);
  return index;
}

}  // namespace jump::planner
