// Loading a solver-study suite from YAML; every problem is collected and reported at once.
#include "jump_planner/study_suite.h"

#include <yaml-cpp/yaml.h>

#include <set>
#include <sstream>

#include "jump/config_dir.h"
#include "jump/types.h"
#include "jump_planner/presets.h"

namespace jump::planner {
namespace {

// Collects problems while reading; throws once at the end.
class Problems {
 public:
  void add(const std::string& what) { list_.push_back(what); }
  void throwIfAny(const std::string& path) const {
    if (list_.empty()) return;
    std::ostringstream os;
    os << "study suite " << path << ": " << list_.size() << " problem(s):";
    for (const auto& p : list_) os << "\n  - " << p;
    throw ConfigError(os.str());
  }

 private:
  std::vector<std::string> list_;
};

template <typename T>
bool readOptional(const YAML::Node& node, const char* key, T& out, const std::string& where, Problems& problems) {
  if (!node[key]) return false;
  try {
    out = node[key].as<T>();
    return true;
  } catch (const YAML::Exception&) {
    problems.add(where + "." + key + ": wrong type");
    return false;
  }
}

Obstacle readObstacle(const YAML::Node& node, const std::string& where, Problems& problems) {
  Obstacle o;
  std::string kind = "ground";
  readOptional(node, "kind", kind, where, problems);
  if (kind == "ground")
    o.kind = Obstacle::Kind::kGround;
  else if (kind == "aerial")
    o.kind = Obstacle::Kind::kAerial;
  else
    problems.add(where + ".kind: '" + kind + "' is neither ground nor aerial");
  for (const char* key : {"start", "end", "height"})
    if (!node[key]) problems.add(where + "." + key + ": missing");
  readOptional(node, "start", o.start, where, problems);
  readOptional(node, "end", o.end, where, problems);
  readOptional(node, "height", o.height, where, problems);
  return o;
}

StudyTask readTask(const YAML::Node& node, const std::string& where, Problems& problems) {
  StudyTask t;
  readOptional(node, "name", t.name, where, problems);
  if (t.name.empty() && !node["preset"]) problems.add(where + ".name: missing");
  std::string preset;
  if (readOptional(node, "preset", preset, where, problems)) {
    // The planner's showcase task (jump_planner/presets.h), geometry chosen against the footprint.
    const auto task = presetTask(preset);
    if (!task) {
      std::string known;
      for (const auto& n : presetNames()) known += (known.empty() ? "" : ", ") + n;
      problems.add(where + ".preset: unknown preset '" + preset + "' (known: " + known + ")");
      return t;
    }
    if (node["family"] || node["distance"] || node["rotation"] || node["obstacles"] || node["landing_height"])
      problems.add(where + ": a preset task takes no family, distance, rotation, landing or obstacles");
    t.task = *task;
    if (t.name.empty()) t.name = preset;
    return t;
  }
  std::string family;
  if (!readOptional(node, "family", family, where, problems)) {
    problems.add(where + ".family: missing");
    return t;
  }
  const auto f = familyFromName(family);
  if (!f) {
    problems.add(where + ".family: unknown family '" + family + "'");
    return t;
  }
  t.task = defaultTask(*f);
  readOptional(node, "distance", t.task.distance, where, problems);
  readOptional(node, "rotation", t.task.rotation, where, problems);
  readOptional(node, "landing_height", t.task.landing_height, where, problems);
  readOptional(node, "landing_surface_start", t.task.landing_surface_start, where, problems);
  if (const auto obstacles = node["obstacles"]) {
    if (!obstacles.IsSequence()) {
      problems.add(where + ".obstacles: must be a list");
    } else {
      for (size_t i = 0; i < obstacles.size(); ++i) {
        const std::string w = where + ".obstacles[" + std::to_string(i) + "]";
        if (!t.task.addObstacle(readObstacle(obstacles[i], w, problems)))
          problems.add(w + ": more than " + std::to_string(kMaxObstacles) + " obstacles");
      }
    }
  }
  const std::string invalid = validateTask(t.task);
  if (!invalid.empty()) problems.add(where + " (" + t.name + "): " + invalid);
  return t;
}

StudyDefaults readDefaults(const YAML::Node& node, Problems& problems) {
  StudyDefaults d;
  if (!node) return d;
  const std::string where = "defaults";
  readOptional(node, "solvers", d.solvers, where, problems);
  readOptional(node, "modes", d.modes, where, problems);
  readOptional(node, "arms", d.arms, where, problems);
  readOptional(node, "seeds", d.seeds, where, problems);
  readOptional(node, "first_seed", d.first_seed, where, problems);
  readOptional(node, "budget", d.budget, where, problems);
  if (d.seeds < 1) problems.add("defaults.seeds: must be >= 1");
  if (d.budget < 1) problems.add("defaults.budget: must be >= 1");
  if (d.modes.empty()) problems.add("defaults.modes: must not be empty");
  return d;
}

}  // namespace

StudySuite loadStudySuite(const std::string& path) {
  YAML::Node root;
  try {
    root = YAML::LoadFile(path);
  } catch (const YAML::Exception& e) {
    throw ConfigError("study suite " + path + ": " + e.what());
  }
  Problems problems;
  StudySuite suite;
  readOptional(root, "name", suite.name, "suite", problems);
  readOptional(root, "description", suite.description, "suite", problems);
  suite.defaults = readDefaults(root["defaults"], problems);
  if (const auto orders = root["tier_orders"]) {
    if (!orders.IsMap()) problems.add("tier_orders: must map names to lists of constraint groups");
    for (const auto& kv : orders) {
      const std::string name = kv.first.as<std::string>("");
      const std::string where = "tier_orders." + name;
      const YAML::Node list = kv.second;
      if (name.empty() || !list.IsSequence() || list.size() != static_cast<size_t>(kNumConstraintGroups)) {
        problems.add(where + ": must list all " + std::to_string(kNumConstraintGroups) + " constraint groups once");
        continue;
      }
      TierOrder order{};
      std::array<bool, kNumConstraintGroups> seen{};
      bool ok = true;
      for (int i = 0; i < kNumConstraintGroups; ++i) {
        const std::string g = list[i].as<std::string>("");
        if (!constraintGroupFromName(g, &order[i])) {
          problems.add(where + ": unknown group '" + g + "'");
          ok = false;
        } else if (seen[static_cast<int>(order[i])]) {
          problems.add(where + ": group '" + g + "' listed twice");
          ok = false;
        } else {
          seen[static_cast<int>(order[i])] = true;
        }
      }
      if (ok) suite.tier_orders[name] = order;
    }
  }
  const auto tasks = root["tasks"];
  if (!tasks || !tasks.IsSequence() || tasks.size() == 0) {
    problems.add("tasks: missing or empty list");
  } else {
    std::set<std::string> names;
    for (size_t i = 0; i < tasks.size(); ++i) {
      StudyTask t = readTask(tasks[i], "tasks[" + std::to_string(i) + "]", problems);
      if (!t.name.empty() && !names.insert(t.name).second) problems.add("tasks[" + std::to_string(i) + "]: duplicate name '" + t.name + "'");
      suite.tasks.push_back(std::move(t));
    }
  }
  problems.throwIfAny(path);
  if (suite.name.empty()) suite.name = path;
  return suite;
}

std::pair<std::string, std::string> splitModeVariant(const std::string& mode) {
  const auto at = mode.find('@');
  if (at == std::string::npos) return {mode, ""};
  return {mode.substr(0, at), mode.substr(at + 1)};
}

PlannerConfig configForMode(const PlannerConfig& base, const StudySuite& suite, const std::string& mode) {
  const std::string variant = splitModeVariant(mode).second;
  if (variant.empty()) return base;
  const auto it = suite.tier_orders.find(variant);
  if (it == suite.tier_orders.end())
    throw std::invalid_argument("mode '" + mode + "': the suite has no tier order '" + variant + "' (tier_orders)");
  PlannerConfig cfg = base;
  cfg.tiers = it->second;
  for (int i = 0; i < kNumConstraintGroups; ++i) cfg.tier_of[static_cast<int>(cfg.tiers[i])] = i;
  return cfg;
}

std::string studySuitePath(const std::string& name) { return ::jump::configDir() + "/study/" + name + ".yaml"; }

}  // namespace jump::planner
