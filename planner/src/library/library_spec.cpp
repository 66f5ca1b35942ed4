// Library spec: reading, validation (every problem collected, reported once) and deterministic expansion
// of the sampled groups into tasks (docs/library.md).
#include "jump_planner/library_spec.h"

#include <yaml-cpp/yaml.h>

#include <cctype>
#include <cstdint>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <functional>
#include <set>
#include <sstream>

#include "jump/config_dir.h"
#include "jump/jump_task_yaml.h"
#include "jump/types.h"
#include "jump/yaml_fields.h"
#include "jump_planner/presets.h"

namespace jump::planner {
namespace {

// A spec parameter: fixed (a number) or sampled uniformly over [lo, hi] (a two-number list).
struct Param {
  bool given = false;
  bool sampled = false;
  double lo = 0, hi = 0;
  double value(double u) const { return sampled ? lo + u * (hi - lo) : lo; }
};

// Lengths and angles of a spec: finite, any sign (validateTask judges the tasks).
constexpr double kAnyValue = 1e6;

// A number (fixed) or a [lo, hi] range with lo <= hi (sampled when lo < hi); not given when absent.
Param readParam(YamlFieldReader& r, const YAML::Node& parent, const char* key) {
  Param out;
  if (!r.has(parent, key)) return out;
  if (parent[key].IsSequence()) {
    const auto range = r.pair(parent, key, -kAnyValue, kAnyValue, YamlFieldReader::PairOrder::kNotAbove);
    out.lo = range[0];
    out.hi = range[1];
    out.sampled = out.hi != out.lo;
  } else {
    out.lo = out.hi = r.scalar(parent, key, -kAnyValue, kAnyValue);
  }
  out.given = true;
  return out;
}

// An optional text.
std::string optionalText(YamlFieldReader& r, const YAML::Node& parent, const char* key, const std::string& fallback) {
  return r.has(parent, key) ? r.text(parent, key) : fallback;
}

// An optional budget factor (> 0), 1 when absent.
double budgetFactor(YamlFieldReader& r, const YAML::Node& n) {
  if (!r.has(n, "budget_factor")) return 1;
  const double f = r.scalar(n, "budget_factor", 0, 1e6);
  if (!(f > 0)) r.error(r.name(n, "budget_factor") + " must be > 0");
  return f > 0 ? f : 1;
}

bool validId(const std::string& id) {
  if (id.empty() || id.size() > 100) return false;
  for (char c : id)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-' || c == '.')) return false;
  return id.front() != '.';
}

std::string resolveConfigPath(const std::string& p) {
  if (p.empty() || p.front() == '/') return p;
  return ::jump::configDir() + "/" + p;
}

// Sampled values are rounded (1 mm, 1 mrad) so ids, records and logs read cleanly.
double roundSample(double v) { return std::round(v * 1000.0) / 1000.0; }

// Obstacle parameters of a group: ground obstacle, aerial obstacle, or a window (both, same extent).
struct ObstacleParams {
  bool present = false;
  Param height, opening, center, center_fraction, width;
};

ObstacleParams readObstacle(YamlFieldReader& r, const YAML::Node& g, const char* key, bool window) {
  ObstacleParams o;
  if (!r.has(g, key)) return o;
  const YAML::Node n = r.section(g, key);
  if (!n.IsDefined() || !n.IsMap()) return o;
  o.present = true;
  const std::string at = r.path(n);
  o.height = readParam(r, n, "height");
  o.center = readParam(r, n, "center");
  o.center_fraction = readParam(r, n, "center_fraction");
  o.width = readParam(r, n, "width");
  if (window) o.opening = readParam(r, n, "opening");
  if (!o.height.given) r.error(at + ": needs 'height'");
  if (!o.width.given) r.error(at + ": needs 'width'");
  if (window && !o.opening.given) r.error(at + ": needs 'opening' (vertical gap above the lower part)");
  if (o.center.given == o.center_fraction.given)
    r.error(at + ": needs exactly one of 'center' (m) or 'center_fraction'");
  return o;
}

struct GroupSpec {
  std::string name;
  JumpFamily family = JumpFamily::kFrontJump;
  long count = 0;
  double budget_factor = 1;
  std::string solver;
  Param distance, rotation;
  ObstacleParams ground, aerial, window;
  bool desk = false;
  Param desk_height, desk_edge_before_landing;
};

// Every sampled parameter of a group, in a fixed order (the Halton dimension order).
std::vector<Param*> sampledParams(GroupSpec* g) {
  std::vector<Param*> all = {&g->distance, &g->rotation, &g->desk_height, &g->desk_edge_before_landing};
  for (ObstacleParams* o : {&g->ground, &g->aerial, &g->window})
    for (Param* q : {&o->height, &o->opening, &o->center, &o->center_fraction, &o->width}) all.push_back(q);
  std::vector<Param*> s;
  for (Param* q : all)
    if (q->sampled) s.push_back(q);
  return s;
}

void addObstacleTo(const ObstacleParams& o, Obstacle::Kind kind, double distance, JumpTask* t,
                   const std::function<double(const Param&)>& val) {
  // The centre is rounded (1 mm), the width kept exact, so start/end are symmetric about the centre.
  const double center = o.center.given ? val(o.center) : roundSample(val(o.center_fraction) * distance);
  const double w = val(o.width);
  Obstacle ob;
  ob.kind = kind;
  ob.start = center - w / 2;
  ob.end = center + w / 2;
  ob.height = val(o.height);
  t->addObstacle(ob);
}

void expandGroup(GroupSpec g, const LibrarySpec& spec, std::vector<LibraryTaskSpec>* out) {
  const std::vector<Param*> dims = sampledParams(&g);
  for (long i = 0; i < g.count; ++i) {
    // Coordinates in [0, 1]: an even grid for one sampled parameter (ends included), Halton points for more.
    std::vector<double> u(dims.size());
    for (size_t d = 0; d < dims.size(); ++d)
      u[d] = dims.size() == 1 ? (g.count == 1 ? 0.5 : static_cast<double>(i) / (g.count - 1))
                              : haltonCoordinate(i, static_cast<int>(d));
    auto val = [&](const Param& q) {
      for (size_t d = 0; d < dims.size(); ++d)
        if (dims[d] == &q) return roundSample(q.value(u[d]));
      return q.lo;
    };
    LibraryTaskSpec ts;
    char num[32];
    std::snprintf(num, sizeof num, "%03ld", i);
    ts.id = g.name + "_" + num;
    ts.group = g.name;
    ts.solver = g.solver.empty() ? spec.solver : g.solver;
    ts.budget = std::max(1L, std::lround(spec.budget * g.budget_factor));
    ts.seed = taskSeed(spec.seed, ts.id);
    JumpTask& t = ts.task;
    t.family = g.family;
    t.distance = g.distance.given ? val(g.distance) : defaultDistance(g.family);
    t.rotation = g.rotation.given ? val(g.rotation) : defaultRotation(g.family);
    if (g.desk) {
      t.landing_height = val(g.desk_height);
      const double sign = t.distance >= 0 ? 1.0 : -1.0;
      t.landing_surface_start = roundSample(t.distance - sign * val(g.desk_edge_before_landing));
    }
    if (g.ground.present) addObstacleTo(g.ground, Obstacle::Kind::kGround, t.distance, &t, val);
    if (g.aerial.present) addObstacleTo(g.aerial, Obstacle::Kind::kAerial, t.distance, &t, val);
    if (g.window.present) {
      addObstacleTo(g.window, Obstacle::Kind::kGround, t.distance, &t, val);
      Obstacle top = t.obstacles[t.num_obstacles - 1];
      top.kind = Obstacle::Kind::kAerial;
      top.height = roundSample(top.height + val(g.window.opening));
      t.addObstacle(top);
    }
    out->push_back(ts);
  }
}

GroupSpec readGroup(YamlFieldReader& r, const YAML::Node& n) {
  GroupSpec g;
  const std::string where = r.path(n);
  g.name = optionalText(r, n, "name", "");
  if (!validId(g.name)) r.error(where + ": needs a 'name' of letters, digits, '_', '-', '.'");
  const std::string fam = optionalText(r, n, "family", "");
  if (const auto f = familyFromName(fam)) g.family = *f;
  else r.error(where + ": unknown or missing family '" + fam + "'");
  g.count = static_cast<long>(r.integer(n, "count", 1, 100000, 0));
  g.budget_factor = budgetFactor(r, n);
  g.solver = optionalText(r, n, "solver", "");
  g.distance = readParam(r, n, "distance");
  g.rotation = readParam(r, n, "rotation");
  g.ground = readObstacle(r, n, "ground_obstacle", false);
  g.aerial = readObstacle(r, n, "aerial_obstacle", false);
  g.window = readObstacle(r, n, "window", true);
  if (r.has(n, "desk")) {
    const YAML::Node d = r.section(n, "desk");
    g.desk = true;
    g.desk_height = readParam(r, d, "height");
    g.desk_edge_before_landing = readParam(r, d, "edge_before_landing");
    if (!g.desk_height.given || !g.desk_edge_before_landing.given)
      r.error(where + ".desk: needs 'height' and 'edge_before_landing'");
  }
  if (sampledParams(&g).empty() && g.count > 1)
    r.error(where + ": count > 1 but no parameter is a range: duplicate tasks");
  return g;
}

LibraryTaskSpec readListedTask(YamlFieldReader& r, const YAML::Node& n, const LibrarySpec& spec) {
  LibraryTaskSpec ts;
  const std::string where = r.path(n);
  ts.id = optionalText(r, n, "id", "");
  if (!validId(ts.id)) r.error(where + ": needs an 'id' of letters, digits, '_', '-', '.'");
  ts.group = "tasks";
  if (r.has(n, "preset")) {
    // The planner's showcase geometry (jump_planner/presets.h) fixes the whole task.
    const std::string name = r.text(n, "preset");
    for (const char* k : kTaskFieldKeys)
      if (r.has(n, k)) r.error(where + ": 'preset' fixes the task: '" + k + "' not allowed with it");
    if (const auto t = presetTask(name)) ts.task = *t;
    else r.error(where + ": unknown preset '" + name + "'");
  } else {
    readTaskFields(r, n, &ts.task);
  }
  ts.budget = std::max(1L, std::lround(spec.budget * budgetFactor(r, n)));
  ts.solver = optionalText(r, n, "solver", spec.solver);
  ts.seed = taskSeed(spec.seed, ts.id);
  return ts;
}

}  // namespace

uint64_t taskSeed(uint64_t spec_seed, const std::string& id) {
  uint64_t h = 1469598103934665603ull;  // FNV-1a 64
  for (unsigned char c : id) h = (h ^ c) * 1099511628211ull;
  uint64_t z = spec_seed ^ h;  // splitmix64 finaliser
  z += 0x9e3779b97f4a7c15ull;
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
  z ^= z >> 31;
  return z == 0 ? 1 : z;
}

uint64_t restartSeed(uint64_t task_seed, int k) {
  return k == 0 ? task_seed : taskSeed(task_seed, "restart " + std::to_string(k));
}

double haltonCoordinate(long index, int dim) {
  static constexpr int kPrimes[] = {2, 3, 5, 7, 11, 13, 17, 19, 23, 29, 31, 37, 41, 43, 47, 53, 59, 61};
  const int base = kPrimes[dim % static_cast<int>(sizeof kPrimes / sizeof kPrimes[0])];
  // Index + 1: the point at 0 would put every coordinate on the lower bound.
  long i = index + 1;
  double f = 1, r = 0;
  while (i > 0) {
    f /= base;
    r += f * static_cast<double>(i % base);
    i /= base;
  }
  return r;
}

namespace {

// The spec's own fields: name, robot and planner config, solver, budget, seed.
void readSpecFields(YamlFieldReader& r, const YAML::Node& root, LibrarySpec* spec) {
  r.has(root, "format");  // checked by the caller
  r.integer(root, "version", 1, 1);
  spec->name = r.text(root, "name");
  if (!validId(spec->name)) r.error("name: needs letters, digits, '_', '-', '.'");
  spec->robot_path = resolveConfigPath(optionalText(r, root, "robot", "robot/mini_cheetah.yaml"));
  spec->planner_config_path = resolveConfigPath(optionalText(r, root, "planner_config", "planner/default.yaml"));
  spec->solver = optionalText(r, root, "solver", "lshade");
  spec->budget = static_cast<long>(r.integer(root, "budget", 1, 1000000000000LL, 0));
  if (r.has(root, "seed")) spec->seed = r.unsignedInteger(root, "seed", UINT64_MAX, 1);
  else spec->seed = 1;
  if (r.has(root, "restarts")) spec->restarts = static_cast<int>(r.integer(root, "restarts", 0, 10));
}

// Groups in spec order (expanded while the spec has no problem), then the listed tasks.
void readTasks(YamlFieldReader& r, const YAML::Node& root, LibrarySpec* spec) {
  if (r.has(root, "groups")) {
    const YAML::Node groups = r.sequence(root, "groups");
    std::set<std::string> names;
    for (size_t i = 0; groups && i < groups.size(); ++i) {
      const YAML::Node n = r.element(groups, i);
      if (!n) continue;
      GroupSpec g = readGroup(r, n);
      if (!g.name.empty() && !names.insert(g.name).second)
        r.error(r.path(n) + ": duplicate group name '" + g.name + "'");
      if (r.ok()) expandGroup(g, *spec, &spec->tasks);
    }
  }
  if (r.has(root, "tasks")) {
    const YAML::Node tasks = r.sequence(root, "tasks");
    for (size_t i = 0; tasks && i < tasks.size(); ++i)
      if (const YAML::Node n = r.element(tasks, i)) spec->tasks.push_back(readListedTask(r, n, *spec));
  }
}

}  // namespace

LibrarySpec parseLibrarySpec(const std::string& yaml_text, const std::string& what) {
  YAML::Node root;
  try {
    root = YAML::Load(yaml_text);
  } catch (const YAML::Exception& e) {
    throw ConfigError(what + ": not valid YAML: " + e.what());
  }
  if (!root.IsMap() || !root["format"] || !root["format"].IsScalar() || root["format"].Scalar() != "jump_library_spec")
    throw ConfigError(what + ": not a library spec (format: jump_library_spec missing)");
  YamlFieldReader r("library spec", what);
  LibrarySpec spec;
  readSpecFields(r, root, &spec);
  readTasks(r, root, &spec);
  if (spec.tasks.empty() && r.ok()) r.error("no tasks (give 'groups' and/or 'tasks')");
  // Every generated task must be valid and its id unique.
  std::set<std::string> ids;
  for (const LibraryTaskSpec& t : spec.tasks) {
    if (!ids.insert(t.id).second) r.error("task '" + t.id + "': duplicate id");
    const std::string why = validateTask(t.task);
    if (!why.empty()) r.error("task '" + t.id + "': invalid task (" + describeTask(t.task) + "): " + why);
  }
  r.rejectUnknownKeys();
  r.finish();
  return spec;
}

LibrarySpec loadLibrarySpec(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw ConfigError("cannot open library spec " + path);
  std::stringstream ss;
  ss << in.rdbuf();
  return parseLibrarySpec(ss.str(), path);
}

}  // namespace jump::planner
