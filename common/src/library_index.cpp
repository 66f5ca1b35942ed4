#include "jump/library_index.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <fstream>
#include <set>
#include <sstream>
#include <sys/stat.h>

#include "jump/atomic_file.h"

namespace jump {
namespace {

void emitVec(YAML::Emitter& e, const Vec3& v) {
  e << YAML::Flow << YAML::BeginSeq << v.x() << v.y() << v.z() << YAML::EndSeq;
}

Vec3 readVec3(const YAML::Node& n, const char* key) {
  const YAML::Node v = n[key];
  if (!v) throw std::runtime_error(std::string("missing field '") + key + "'");
  if (!v.IsSequence() || v.size() != 3) throw std::runtime_error(std::string("field '") + key + "' must hold 3 numbers");
  Vec3 out(v[0].as<double>(), v[1].as<double>(), v[2].as<double>());
  if (!out.allFinite()) throw std::runtime_error(std::string("field '") + key + "' is not finite");
  return out;
}

template <typename T>
T require(const YAML::Node& n, const char* key) {
  const YAML::Node v = n[key];
  if (!v) throw std::runtime_error(std::string("missing field '") + key + "'");
  try {
    return v.as<T>();
  } catch (const YAML::Exception&) {
    throw std::runtime_error(std::string("field '") + key + "' has the wrong type");
  }
}

double requireFinite(const YAML::Node& n, const char* key) {
  const double v = require<double>(n, key);
  if (!std::isfinite(v)) throw std::runtime_error(std::string("field '") + key + "' is not finite");
  return v;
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
CertificationRecord parseCertification(const YAML::Node& c, const std::string& file) {
  CertificationRecord r;
  r.certified = require<bool>(c, "certified");
  r.landing_position_error_m = requireFinite(c, "landing_position_error_m");
  r.landing_orientation_error_rad = requireFinite(c, "landing_orientation_error_rad");
  r.non_foot_contacts = require<int>(c, "non_foot_contacts");
  r.stood_after = require<bool>(c, "stood_after");
  r.peak_torque_nm = requireFinite(c, "peak_torque_nm");
  r.certified_tight = c["certified_tight"] ? require<bool>(c, "certified_tight")
                                           : r.certified && r.landing_position_error_m <= kTightPositionM &&
                                                 r.landing_orientation_error_rad <= kTightOrientationRad;
  r.rollouts = c["rollouts"] ? require<int>(c, "rollouts") : 0;
  if (r.rollouts < 0) throw std::runtime_error("field 'rollouts' must be >= 0");
  if (r.rollouts == 0) {
    setNominalOnlyRecord(&r);
  } else {
    r.success_rate = requireFinite(c, "success_rate");
    r.success_rate_tight = requireFinite(c, "success_rate_tight");
    r.worst_landing_position_error_m = requireFinite(c, "worst_landing_position_error_m");
    r.worst_landing_orientation_error_rad = requireFinite(c, "worst_landing_orientation_error_rad");
    if (!(r.success_rate >= 0 && r.success_rate <= 1) || !(r.success_rate_tight >= 0 && r.success_rate_tight <= 1))
      throw std::runtime_error("success rates must be in [0, 1]");
  }
  if (c["seed"]) r.seed = require<uint64_t>(c, "seed");
  const std::string suffix = "_refined.traj";
  const bool refined_name = file.size() > suffix.size() && file.compare(file.size() - suffix.size(), suffix.size(), suffix) == 0;
  r.refined = c["refined"] ? require<bool>(c, "refined") : refined_name;
  if (c["judge_crc"]) r.judge_crc = require<uint32_t>(c, "judge_crc");
  return r;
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

LibraryEntry parseEntry(const YAML::Node& n, const std::string& library_dir) {
  LibraryEntry e;
  e.id = require<std::string>(n, "id");
  if (!plainName(e.id, 200))
    throw std::runtime_error("id must be 1-200 letters, digits, '_', '-' or '.' (not first)");
  const std::string family = require<std::string>(n, "family");
  const auto f = familyFromName(family);
  if (!f) throw std::runtime_error("unknown family '" + family + "'");
  e.task.family = *f;
  e.file = require<std::string>(n, "file");
  if (!plainPath(e.file))
    throw std::runtime_error("file must be a plain name inside the library directory (letters, digits, '_', "
                             "'-', '.', not first; '/' between names)");
  e.feasible = require<bool>(n, "feasible");
  if (n["violated"])
    for (const auto& v : n["violated"]) e.violated.push_back(v.as<std::string>());
  const YAML::Node task = n["task"];
  if (!task) throw std::runtime_error("missing field 'task'");
  e.task.distance = requireFinite(task, "distance");
  e.task.rotation = requireFinite(task, "rotation");
  e.task.landing_height = requireFinite(task, "landing_height");
  e.task.landing_surface_start = requireFinite(task, "landing_surface_start");
  if (task["obstacles"]) {
    for (const auto& o : task["obstacles"]) {
      Obstacle ob;
      const std::string kind = require<std::string>(o, "kind");
      if (kind == "ground") ob.kind = Obstacle::Kind::kGround;
      else if (kind == "aerial") ob.kind = Obstacle::Kind::kAerial;
      else throw std::runtime_error("unknown obstacle kind '" + kind + "'");
      ob.start = requireFinite(o, "start");
      ob.end = requireFinite(o, "end");
      ob.height = requireFinite(o, "height");
      if (!e.task.addObstacle(ob)) throw std::runtime_error("more than " + std::to_string(kMaxObstacles) + " obstacles");
    }
  }
  const std::string why = validateTask(e.task);
  if (!why.empty()) throw std::runtime_error("invalid task: " + why);
  e.pos_d = readVec3(n, "pos_d");
  e.rpy_d = readVec3(n, "rpy_d");
  e.optimal_energy_cost = requireFinite(n, "optimal_energy_cost");
  const YAML::Node d = n["optimal_design"];
  if (!d || !d.IsSequence()) throw std::runtime_error("missing field 'optimal_design'");
  // Design vectors are 10-23 long; a cap refuses an anchored huge list aliased into every entry before copying.
  constexpr size_t kMaxDesignSize = 64;
  if (d.size() > kMaxDesignSize)
    throw std::runtime_error("optimal_design has " + std::to_string(d.size()) + " values (at most " +
                             std::to_string(kMaxDesignSize) + ")");
  for (const auto& x : d) {
    e.optimal_design.push_back(x.as<double>());
    if (!std::isfinite(e.optimal_design.back())) throw std::runtime_error("optimal_design holds a non-finite value");
  }
  e.optimal_3phase_time = readVec3(n, "optimal_3phase_time");
  if (n["solver"]) e.solver = n["solver"].as<std::string>();
  if (n["seed"]) e.seed = n["seed"].as<uint64_t>();
  if (n["evaluations"]) e.evaluations = n["evaluations"].as<long>();
  if (n["seconds"]) e.seconds = n["seconds"].as<double>();
  if (const YAML::Node c = n["certification"]) {
    e.has_certification = true;
    e.certification = parseCertification(c, e.file);
  }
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
  try {  // a scalar of the wrong type (format: [x], version: abc) is a ConfigError like any other
    if (!root.IsMap() || !root["format"] || root["format"].as<std::string>() != "jump_library_index")
      throw ConfigError("not a library index (format: jump_library_index missing)");
    index.version = root["version"] ? root["version"].as<int>() : 0;
    if (root["robot"]) index.robot = root["robot"].as<std::string>();
  } catch (const YAML::Exception& ex) {
    throw ConfigError(std::string("library index header: ") + ex.what());
  }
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
