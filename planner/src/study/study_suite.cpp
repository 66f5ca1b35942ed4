// Loading a solver-study suite from YAML; every problem is collected and reported at once.
#include "jump_planner/study_suite.h"

#include <yaml-cpp/yaml.h>

#include <cstdint>
#include <set>

#include "jump/config_dir.h"
#include "jump/jump_task_yaml.h"
#include "jump/yaml_fields.h"
#include "jump_planner/presets.h"

namespace jump::planner {
namespace {

constexpr long long kMaxCount = 1000000000LL;

StudyTask readTask(YamlFieldReader& r, const YAML::Node& node) {
  StudyTask t;
  if (r.has(node, "name")) t.name = r.text(node, "name");
  if (r.has(node, "preset")) {
    // The planner's showcase task (jump_planner/presets.h), geometry chosen against the footprint.
    const std::string preset = r.text(node, "preset");
    bool fields = false;
    for (const char* key : kTaskFieldKeys) fields = r.has(node, key) || fields;
    if (fields)
      r.error(r.name(node, "preset") + ": a preset task takes no family, distance, rotation, landing or obstacles");
    const auto task = presetTask(preset);
    if (!task) {
      std::string known;
      for (const auto& n : presetNames()) known += (known.empty() ? "" : ", ") + n;
      r.error(r.name(node, "preset") + ": unknown preset '" + preset + "' (known: " + known + ")");
      return t;
    }
    t.task = *task;
    if (t.name.empty()) t.name = preset;
    return t;
  }
  if (t.name.empty()) r.error("missing field '" + r.name(node, "name") + "'");
  if (!readTaskFields(r, node, &t.task)) return t;
  const std::string invalid = validateTask(t.task);
  if (!invalid.empty()) r.error(r.path(node) + " (" + t.name + "): " + invalid);
  return t;
}

StudyDefaults readDefaults(YamlFieldReader& r, const YAML::Node& root) {
  StudyDefaults d;
  if (!r.has(root, "defaults")) return d;
  const YAML::Node n = r.section(root, "defaults");
  if (r.has(n, "solvers")) d.solvers = r.texts(n, "solvers");
  if (r.has(n, "modes")) d.modes = r.texts(n, "modes");
  if (r.has(n, "arms")) d.arms = r.texts(n, "arms");
  if (r.has(n, "seeds")) d.seeds = static_cast<int>(r.integer(n, "seeds", 1, kMaxCount, d.seeds));
  if (r.has(n, "first_seed"))
    d.first_seed = r.unsignedInteger(n, "first_seed", UINT64_MAX, d.first_seed);
  if (r.has(n, "budget")) d.budget = static_cast<long>(r.integer(n, "budget", 1, kMaxCount, d.budget));
  if (d.modes.empty()) r.error("defaults.modes: must not be empty");
  return d;
}

// tier_orders: {name: [every constraint group once, lowest priority first]}.
void readTierOrders(YamlFieldReader& r, const YAML::Node& root, std::map<std::string, TierOrder>* out) {
  if (!r.has(root, "tier_orders")) return;
  const YAML::Node orders = r.section(root, "tier_orders");
  for (const std::string& name : r.keys(orders)) {
    const std::string where = r.name(orders, name.c_str());
    const std::vector<std::string> groups = r.texts(orders, name.c_str());
    if (groups.size() != static_cast<size_t>(kNumConstraintGroups)) {
      r.error(where + ": must list all " + std::to_string(kNumConstraintGroups) + " constraint groups once");
      continue;
    }
    TierOrder order{};
    std::array<bool, kNumConstraintGroups> seen{};
    bool ok = true;
    for (int i = 0; i < kNumConstraintGroups; ++i) {
      const std::string& g = groups[i];
      if (!constraintGroupFromName(g, &order[i])) {
        r.error(where + ": unknown group '" + g + "'");
        ok = false;
      } else if (seen[static_cast<int>(order[i])]) {
        r.error(where + ": group '" + g + "' listed twice");
        ok = false;
      } else {
        seen[static_cast<int>(order[i])] = true;
      }
    }
    if (ok) (*out)[name] = order;
  }
}

}  // namespace

StudySuite loadStudySuite(const std::string& path) {
  const YAML::Node root = loadYamlFile("study suite", path);
  YamlFieldReader r("study suite", path);
  StudySuite suite;
  if (r.has(root, "name")) suite.name = r.text(root, "name");
  if (r.has(root, "description")) suite.description = r.text(root, "description");
  suite.defaults = readDefaults(r, root);
  readTierOrders(r, root, &suite.tier_orders);
  const YAML::Node tasks = r.sequence(root, "tasks", 1);
  std::set<std::string> names;
  for (size_t i = 0; tasks && i < tasks.size(); ++i) {
    const YAML::Node n = r.element(tasks, i);
    if (!n) continue;
    StudyTask t = readTask(r, n);
    if (!t.name.empty() && !names.insert(t.name).second)
      r.error("tasks[" + std::to_string(i) + "]: duplicate name '" + t.name + "'");
    suite.tasks.push_back(std::move(t));
  }
  r.rejectUnknownKeys();
  r.finish();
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
