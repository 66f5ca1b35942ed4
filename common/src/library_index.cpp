#include "jump/library_index.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cctype>
#include <climits>
#include <cmath>
#include <cstdint>
#include <fstream>
#include <limits>
#include <set>
#include <sstream>
#include <sys/stat.h>

#include "jump/atomic_file.h"
#include "jump/jump_task_yaml.h"
#include "jump/yaml_fields.h"

namespace jump {
namespace {

void emitVec(YAML::Emitter& e, const Vec3& v) {
  e << YAML::Flow << YAML::BeginSeq << v.x() << v.y() << v.z() << YAML::EndSeq;
}

// Energies, errors, times, positions: any finite number.
constexpr double kAnyFinite = std::numeric_limits<double>::max();

// The entry's problems so far, one message (the entry is refused with them).
void refuseIfAny(const YamlFieldReader& r) {
  if (r.ok()) return;
  std::string all;
  for (const auto& e : r.errors()) all += (all.empty() ? "" : "; ") + e;
  throw std::runtime_error(all);
}

// The tightened bar of a nominal-only record written without `certified_tight`.
constexpr double kTightPositionM = 0.05;
constexpr double kTightOrientationRad = 5.0 * M_PI / 180.0;

bool fileExists(const std::string& path) {
  struct stat st;
  return ::stat(path.c_str(), &st) == 0 && S_ISREG(st.st_mode);
}

// A certification record. Records without the robust fields are nominal-only certificates (rollouts 0): their
// rates and worst cases follow from the nominal run; `refined` then follows the refinement's file name.
CertificationRecord parseCertification(YamlFieldReader& r, const YAML::Node& c, const std::string& file) {
  CertificationRecord rec;
  rec.certified = r.flag(c, "certified");
  rec.landing_position_error_m = r.scalar(c, "landing_position_error_m", -kAnyFinite, kAnyFinite);
  rec.landing_orientation_error_rad = r.scalar(c, "landing_orientation_error_rad", -kAnyFinite, kAnyFinite);
  rec.non_foot_contacts = static_cast<int>(r.integer(c, "non_foot_contacts", INT_MIN, INT_MAX));
  rec.stood_after = r.flag(c, "stood_after");
  rec.peak_torque_nm = r.scalar(c, "peak_torque_nm", -kAnyFinite, kAnyFinite);
  rec.certified_tight = r.has(c, "certified_tight")
                            ? r.flag(c, "certified_tight")
                            : rec.certified && rec.landing_position_error_m <= kTightPositionM &&
                                  rec.landing_orientation_error_rad <= kTightOrientationRad;
  rec.rollouts = r.has(c, "rollouts") ? static_cast<int>(r.integer(c, "rollouts", 0, INT_MAX)) : 0;
  const char* robust[] = {"success_rate", "success_rate_tight", "worst_landing_position_error_m",
                          "worst_landing_orientation_error_rad"};
  if (rec.rollouts == 0) {
    for (const char* key : robust) r.has(c, key);  // written for every record; a nominal-only one derives them
    setNominalOnlyRecord(&rec);
  } else {
    rec.success_rate = r.scalar(c, "success_rate", 0, 1);
    rec.success_rate_tight = r.scalar(c, "success_rate_tight", 0, 1);
    rec.worst_landing_position_error_m = r.scalar(c, "worst_landing_position_error_m", -kAnyFinite, kAnyFinite);
    rec.worst_landing_orientation_error_rad =
        r.scalar(c, "worst_landing_orientation_error_rad", -kAnyFinite, kAnyFinite);
  }
  if (r.has(c, "seed")) rec.seed = r.unsignedInteger(c, "seed", UINT64_MAX);
  const std::string suffix = "_refined.traj";
  const bool refined_name = file.size() > suffix.size() && file.compare(file.size() - suffix.size(), suffix.size(), suffix) == 0;
  rec.refined = r.has(c, "refined") ? r.flag(c, "refined") : refined_name;
  if (r.has(c, "judge_crc")) rec.judge_crc = static_cast<uint32_t>(r.unsignedInteger(c, "judge_crc", UINT32_MAX));
  return rec;
}

// Ids and file names are what the builder makes them: letters, digits, '_', '-', '.', not starting with '.'
// (library_spec.cpp's validId), file names a '/'-separated path of such names. Anything else (control
// characters, bytes that are not UTF-8, which the YAML writer would not write back as read) is refused:
// ids end up in log lines and jump_status.
bool plainName(const std::string& s, size_t max_size) {
  if (s.empty() || s.size() > max_size || s.front() == '.') return false;
  for (char c : s)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-' || c == '.')) return false;
  return true;
}
bool plainPath(const std::string& s) {
  if (s.empty() || s.size() > 255) return false;
  size_t at = 0;
  for (;;) {
    const size_t slash = s.find('/', at);
    if (!plainName(s.substr(at, slash == std::string::npos ? std::string::npos : slash - at), 255)) return false;
    if (slash == std::string::npos) return true;
    at = slash + 1;
  }
}

// For messages: bytes outside printable ASCII as \xNN (no terminal control sequences from a file in a log),
// at most 80 characters.
std::string printable(const std::string& s) {
  std::string out;
  for (unsigned char c : s) {
    if (out.size() >= 80) return out + "...";
    if (c >= 0x20 && c < 0x7f) {
      out += static_cast<char>(c);
    } else {
      static const char* hex = "0123456789abcdef";
      out += "\\x";
      out += hex[c >> 4];
      out += hex[c & 15];
    }
  }
  return out;
}

// The task: the entry's family and its geometry (every field written, obstacles optional).
void readEntryTask(YamlFieldReader& r, const YAML::Node& n, JumpTask* t) {
  const std::string family = r.text(n, "family");
  refuseIfAny(r);
  const auto f = familyFromName(family);
  if (!f) throw std::runtime_error("unknown family '" + family + "'");
  t->family = *f;
  const YAML::Node task = r.section(n, "task");
  t->distance = r.scalar(task, "distance", -kAnyFinite, kAnyFinite);
  t->rotation = r.scalar(task, "rotation", -kAnyFinite, kAnyFinite);
  t->landing_height = r.scalar(task, "landing_height", -kAnyFinite, kAnyFinite);
  t->landing_surface_start = r.scalar(task, "landing_surface_start", -kAnyFinite, kAnyFinite);
  readObstacles(r, task, t);
  refuseIfAny(r);
  const std::string why = validateTask(*t);
  if (!why.empty()) throw std::runtime_error("invalid task: " + why);
}

// The optimum design vector, at most 64 finite numbers: design vectors are 10-23 long; the cap refuses an
// anchored huge list aliased into every entry before copying.
std::vector<double> readDesign(YamlFieldReader& r, const YAML::Node& entry) {
  constexpr size_t kMaxDesignSize = 64;
  const YAML::Node d = entry["optimal_design"];
  if (d && !d.IsSequence()) {
    r.has(entry, "optimal_design");
    r.error(r.name(entry, "optimal_design") + " must be a list of numbers");
    return {};
  }
  const size_t size = d ? d.size() : 0;
  if (size > kMaxDesignSize)
    throw std::runtime_error("optimal_design has " + std::to_string(size) + " values (at most " +
                             std::to_string(kMaxDesignSize) + ")");
  std::vector<double> design(size, 0.0);
  r.numbers(entry, "optimal_design", design.data(), static_cast<int>(size), -kAnyFinite, kAnyFinite);
  for (const double v : design)
    if (!std::isfinite(v)) throw std::runtime_error("optimal_design holds a non-finite value");
  return design;
}

LibraryEntry parseEntry(const YAML::Node& n, const std::string& library_dir) {
  YamlFieldReader r("library index entry", "");
  LibraryEntry e;
  e.id = r.text(n, "id");
  refuseIfAny(r);
  if (!plainName(e.id, 200))
    throw std::runtime_error("id must be 1-200 letters, digits, '_', '-' or '.' (not first)");
  readEntryTask(r, n, &e.task);
  e.file = r.text(n, "file");
  refuseIfAny(r);
  if (!plainPath(e.file))
    throw std::runtime_error("file must be a plain name inside the library directory (letters, digits, '_', "
                             "'-', '.', not first; '/' between names)");
  e.feasible = r.flag(n, "feasible");
  if (r.has(n, "violated")) e.violated = r.texts(n, "violated");
  e.pos_d = r.vec3(n, "pos_d", -kAnyFinite, kAnyFinite);
  e.rpy_d = r.vec3(n, "rpy_d", -kAnyFinite, kAnyFinite);
  e.optimal_energy_cost = r.scalar(n, "optimal_energy_cost", -kAnyFinite, kAnyFinite);
  e.optimal_design = readDesign(r, n);
  e.optimal_3phase_time = r.vec3(n, "optimal_3phase_time", -kAnyFinite, kAnyFinite);
  if (r.has(n, "solver")) e.solver = r.text(n, "solver");
  if (r.has(n, "seed")) e.seed = r.unsignedInteger(n, "seed", UINT64_MAX);
  if (r.has(n, "evaluations")) e.evaluations = static_cast<long>(r.integer(n, "evaluations", LONG_MIN, LONG_MAX));
  if (r.has(n, "seconds")) e.seconds = r.scalar(n, "seconds", -kAnyFinite, kAnyFinite);
  if (r.has(n, "certification")) {
    e.has_certification = true;
    e.certification = parseCertification(r, r.section(n, "certification"), e.file);
  }
  r.rejectUnknownKeys();
  refuseIfAny(r);
  if (!library_dir.empty() && !fileExists(library_dir + "/" + e.file))
    throw std::runtime_error("names missing file '" + e.file + "'");
  return e;
}

}  // namespace

void setNominalOnlyRecord(CertificationRecord* r) {
  r->rollouts = 0;
  r->success_rate = r->certified ? 1.0 : 0.0;
  r->success_rate_tight = r->certified_tight ? 1.0 : 0.0;
  r->worst_landing_position_error_m = r->landing_position_error_m;
  r->worst_landing_orientation_error_rad = r->landing_orientation_error_rad;
}

void LibraryIndex::sortByEnergy() {
  std::stable_sort(entries.begin(), entries.end(), [](const LibraryEntry& a, const LibraryEntry& b) {
    if (a.feasible != b.feasible) return a.feasible;  // feasible first
    if (a.optimal_energy_cost != b.optimal_energy_cost) return a.optimal_energy_cost < b.optimal_energy_cost;
    return a.id < b.id;
  });
}

std::string encodeLibraryIndex(const LibraryIndex& index) {
  YAML::Emitter e;
  e.SetDoublePrecision(17);
  e << YAML::BeginMap;
  e << YAML::Key << "format" << YAML::Value << "jump_library_index";
  e << YAML::Key << "version" << YAML::Value << index.version;
  e << YAML::Key << "robot" << YAML::Value << index.robot;
  e << YAML::Key << "entries" << YAML::Value << YAML::BeginSeq;
  for (const auto& en : index.entries) {
    e << YAML::BeginMap;
    e << YAML::Key << "id" << YAML::Value << en.id;
    e << YAML::Key << "family" << YAML::Value << familyName(en.task.family);
    e << YAML::Key << "file" << YAML::Value << en.file;
    e << YAML::Key << "feasible" << YAML::Value << en.feasible;
    e << YAML::Key << "violated" << YAML::Value << YAML::Flow << en.violated;
    e << YAML::Key << "task" << YAML::Value << YAML::BeginMap;
    e << YAML::Key << "distance" << YAML::Value << en.task.distance;
    e << YAML::Key << "rotation" << YAML::Value << en.task.rotation;
    e << YAML::Key << "landing_height" << YAML::Value << en.task.landing_height;
    e << YAML::Key << "landing_surface_start" << YAML::Value << en.task.landing_surface_start;
    e << YAML::Key << "obstacles" << YAML::Value << YAML::BeginSeq;
    for (int i = 0; i < en.task.num_obstacles; ++i) {
      const Obstacle& o = en.task.obstacles[i];
      e << YAML::Flow << YAML::BeginMap;
      e << YAML::Key << "kind" << YAML::Value << (o.kind == Obstacle::Kind::kGround ? "ground" : "aerial");
      e << YAML::Key << "start" << YAML::Value << o.start;
      e << YAML::Key << "end" << YAML::Value << o.end;
      e << YAML::Key << "height" << YAML::Value << o.height;
      e << YAML::EndMap;
    }
    e << YAML::EndSeq << YAML::EndMap;
    e << YAML::Key << "pos_d" << YAML::Value;
    emitVec(e, en.pos_d);
    e << YAML::Key << "rpy_d" << YAML::Value;
    emitVec(e, en.rpy_d);
    e << YAML::Key << "optimal_energy_cost" << YAML::Value << en.optimal_energy_cost;
    e << YAML::Key << "optimal_design" << YAML::Value << YAML::Flow << en.optimal_design;
    e << YAML::Key << "optimal_3phase_time" << YAML::Value;
    emitVec(e, en.optimal_3phase_time);
    e << YAML::Key << "solver" << YAML::Value << en.solver;
    e << YAML::Key << "seed" << YAML::Value << en.seed;
    e << YAML::Key << "evaluations" << YAML::Value << en.evaluations;
    e << YAML::Key << "seconds" << YAML::Value << en.seconds;
    if (en.has_certification) {
      const CertificationRecord& c = en.certification;
      e << YAML::Key << "certification" << YAML::Value << YAML::BeginMap;
      e << YAML::Key << "certified" << YAML::Value << c.certified;
      e << YAML::Key << "landing_position_error_m" << YAML::Value << c.landing_position_error_m;
      e << YAML::Key << "landing_orientation_error_rad" << YAML::Value << c.landing_orientation_error_rad;
      e << YAML::Key << "non_foot_contacts" << YAML::Value << c.non_foot_contacts;
      e << YAML::Key << "stood_after" << YAML::Value << c.stood_after;
      e << YAML::Key << "peak_torque_nm" << YAML::Value << c.peak_torque_nm;
      e << YAML::Key << "certified_tight" << YAML::Value << c.certified_tight;
      e << YAML::Key << "rollouts" << YAML::Value << c.rollouts;
      e << YAML::Key << "seed" << YAML::Value << c.seed;
      e << YAML::Key << "success_rate" << YAML::Value << c.success_rate;
      e << YAML::Key << "success_rate_tight" << YAML::Value << c.success_rate_tight;
      e << YAML::Key << "worst_landing_position_error_m" << YAML::Value << c.worst_landing_position_error_m;
      e << YAML::Key << "worst_landing_orientation_error_rad" << YAML::Value << c.worst_landing_orientation_error_rad;
      e << YAML::Key << "refined" << YAML::Value << c.refined;
      e << YAML::Key << "judge_crc" << YAML::Value << c.judge_crc;
      e << YAML::EndMap;
    }
    e << YAML::EndMap;
  }
  e << YAML::EndSeq << YAML::EndMap;
  return std::string(e.c_str()) + "\n";
}

void writeLibraryIndex(const std::string& path, const LibraryIndex& index) {
  const std::string text = encodeLibraryIndex(index);
  writeFileAtomically(path, text.data(), text.size());
}

LibraryIndex decodeLibraryIndex(const std::string& yaml_text, IndexLoadReport* report, const std::string& library_dir) {
  YAML::Node root;
  try {
    root = YAML::Load(yaml_text);
  } catch (const YAML::Exception& ex) {
    throw ConfigError(std::string("library index is not valid YAML: ") + ex.what());
  }
  LibraryIndex index;
  if (!root.IsMap() || !root["format"] || !root["format"].IsScalar() || root["format"].Scalar() != "jump_library_index")
    throw ConfigError("not a library index (format: jump_library_index missing)");
  // Other top-level keys are allowed (the library builder's task records add `builder`); an entry's are not.
  YamlFieldReader header("library index", "header");
  index.version = static_cast<int>(header.integer(root, "version", INT_MIN, INT_MAX));
  if (header.has(root, "robot")) index.robot = header.text(root, "robot");
  header.finish();
  if (index.version != 1) throw ConfigError("unsupported library index version " + std::to_string(index.version));
  const YAML::Node entries = root["entries"];
  if (!entries || !entries.IsSequence()) throw ConfigError("library index has no 'entries' list");
  std::set<std::string> ids;
  for (size_t i = 0; i < entries.size(); ++i) {
    const YAML::Node n = entries[i];
    std::string label = "entry " + std::to_string(i);
    try {
      if (n["id"]) label += " '" + printable(n["id"].as<std::string>()) + "'";
      LibraryEntry e = parseEntry(n, library_dir);
      if (!ids.insert(e.id).second) throw std::runtime_error("duplicate id");
      index.entries.push_back(std::move(e));
    } catch (const std::exception& ex) {
      if (report) report->errors.push_back(label + ": " + ex.what());
    }
  }
  return index;
}

LibraryIndex readLibraryIndex(const std::string& path, IndexLoadReport* report, const std::string& library_dir) {
  std::ifstream in(path);
  if (!in) throw ConfigError("cannot open library index " + path);
  std::stringstream ss;
  ss << in.rdbuf();
  try {
    return decodeLibraryIndex(ss.str(), report, library_dir);
  } catch (const ConfigError& e) {
    throw ConfigError(path + ": " + e.what());
  }
}

}  // namespace jump
