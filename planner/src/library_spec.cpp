// Library spec: reading, validation (every problem collected, reported once) and deterministic expansion
// of the sampled groups into tasks (docs/library.md).
#include "jump_planner/library_spec.h"

#include <yaml-cpp/yaml.h>

#include <cctype>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <functional>
#include <set>
#include <sstream>

#include "jump/config_dir.h"
#include "jump/types.h"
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

// Problems are collected here; the spec is refused once with the full list.
struct Problems {
  std::vector<std::string> list;
  void add(const std::string& where, const std::string& what) { list.push_back(where + ": " + what); }
};

void checkKeys(const YAML::Node& n, const std::set<std::string>& known, const std::string& where, Problems* p) {
  if (!n.IsMap()) return;
  for (const auto& kv : n) {
    const std::string k = kv.first.as<std::string>();
    if (!known.count(k)) p->add(where, "unknown key '" + k + "'");
  }
}

Param readParam(const YAML::Node& parent, const char* key, const std::string& where, Problems* p) {
  Param out;
  const YAML::Node n = parent[key];
  if (!n) return out;
  const std::string at = where + "." + key;
  try {
    if (n.IsScalar()) {
      out.lo = out.hi = n.as<double>();
    } else if (n.IsSequence() && n.size() == 2) {
      out.lo = n[0].as<double>();
      out.hi = n[1].as<double>();
      out.sampled = out.hi != out.lo;
      if (out.hi < out.lo) p->add(at, "range [lo, hi] needs lo <= hi");
    } else {
      p->add(at, "must be a number or a [lo, hi] range");
      return out;
    }
  } catch (const YAML::Exception&) {
    p->add(at, "must be a number or a [lo, hi] range of numbers");
    return out;
  }
  if (!std::isfinite(out.lo) || !std::isfinite(out.hi)) p->add(at, "must be finite");
  out.given = true;
  return out;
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

ObstacleParams readObstacle(const YAML::Node& g, const char* key, bool window, const std::string& where,
                            Problems* p) {
  ObstacleParams o;
  const YAML::Node n = g[key];
  if (!n) return o;
  const std::string at = where + "." + key;
  if (!n.IsMap()) {
    p->add(at, "must be a map");
    return o;
  }
  o.present = true;
  std::set<std::string> known = {"height", "center", "center_fraction", "width"};
  if (window) known.insert("opening");
  checkKeys(n, known, at, p);
  o.height = readParam(n, "height", at, p);
  o.center = readParam(n, "center", at, p);
  o.center_fraction = readParam(n, "center_fraction", at, p);
  o.width = readParam(n, "width", at, p);
  if (window) o.opening = readParam(n, "opening", at, p);
  if (!o.height.given) p->add(at, "needs 'height'");
  if (!o.width.given) p->add(at, "needs 'width'");
  if (window && !o.opening.given) p->add(at, "needs 'opening' (vertical gap above the lower part)");
  if (o.center.given == o.center_fraction.given) p->add(at, "needs exactly one of 'center' (m) or 'center_fraction'");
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

GroupSpec readGroup(const YAML::Node& n, const std::string& where, Problems* p) {
  GroupSpec g;
  checkKeys(n,
            {"name", "family", "count", "budget_factor", "solver", "distance", "rotation", "ground_obstacle",
             "aerial_obstacle", "window", "desk"},
            where, p);
  try {
    g.name = n["name"] ? n["name"].as<std::string>() : "";
    if (!validId(g.name)) p->add(where, "needs a 'name' of letters, digits, '_', '-', '.'");
    const std::string fam = n["family"] ? n["family"].as<std::string>() : "";
    if (const auto f = familyFromName(fam)) g.family = *f;
    else p->add(where, "unknown or missing family '" + fam + "'");
    g.count = n["count"] ? n["count"].as<long>() : 0;
    if (g.count < 1 || g.count > 100000) p->add(where, "count must be in [1, 100000]");
    if (n["budget_factor"]) g.budget_factor = n["budget_factor"].as<double>();
    if (!(g.budget_factor > 0) || !std::isfinite(g.budget_factor)) p->add(where, "budget_factor must be > 0");
    if (n["solver"]) g.solver = n["solver"].as<std::string>();
  } catch (const YAML::Exception& e) {
    p->add(where, std::string("wrong type: ") + e.what());
  }
  g.distance = readParam(n, "distance", where, p);
  g.rotation = readParam(n, "rotation", where, p);
  g.ground = readObstacle(n, "ground_obstacle", false, where, p);
  g.aerial = readObstacle(n, "aerial_obstacle", false, where, p);
  g.window = readObstacle(n, "window", true, where, p);
  if (const YAML::Node d = n["desk"]) {
    g.desk = true;
    checkKeys(d, {"height", "edge_before_landing"}, where + ".desk", p);
    g.desk_height = readParam(d, "height", where + ".desk", p);
    g.desk_edge_before_landing = readParam(d, "edge_before_landing", where + ".desk", p);
    if (!g.desk_height.given || !g.desk_edge_before_landing.given)
      p->add(where + ".desk", "needs 'height' and 'edge_before_landing'");
  }
  if (sampledParams(&g).empty() && g.count > 1) p->add(where, "count > 1 but no parameter is a range: duplicate tasks");
  return g;
}

LibraryTaskSpec readListedTask(const YAML::Node& n, const LibrarySpec& spec, const std::string& where, Problems* p) {
  LibraryTaskSpec ts;
  checkKeys(n,
            {"id", "preset", "family", "distance", "rotation", "landing_height", "landing_surface_start", "obstacles",
             "budget_factor", "solver"},
            where, p);
  try {
    ts.id = n["id"] ? n["id"].as<std::string>() : "";
    if (!validId(ts.id)) p->add(where, "needs an 'id' of letters, digits, '_', '-', '.'");
    ts.group = "tasks";
    if (n["preset"]) {
      // The planner's showcase geometry (jump_planner/presets.h) fixes the whole task.
      const std::string name = n["preset"].as<std::string>();
      for (const char* k : {"family", "distance", "rotation", "landing_height", "landing_surface_start", "obstacles"})
        if (n[k]) p->add(where, std::string("'preset' fixes the task: '") + k + "' not allowed with it");
      if (const auto t = presetTask(name)) ts.task = *t;
      else p->add(where, "unknown preset '" + name + "'");
    } else {
      const std::string fam = n["family"] ? n["family"].as<std::string>() : "";
      if (const auto f = familyFromName(fam)) ts.task = defaultTask(*f);
      else p->add(where, "unknown or missing family '" + fam + "'");
      if (n["distance"]) ts.task.distance = n["distance"].as<double>();
      if (n["rotation"]) ts.task.rotation = n["rotation"].as<double>();
      if (n["landing_height"]) ts.task.landing_height = n["landing_height"].as<double>();
      if (n["landing_surface_start"]) ts.task.landing_surface_start = n["landing_surface_start"].as<double>();
      if (const YAML::Node obs = n["obstacles"]) {
        for (size_t i = 0; i < obs.size(); ++i) {
          const std::string at = where + ".obstacles[" + std::to_string(i) + "]";
          checkKeys(obs[i], {"kind", "start", "end", "height"}, at, p);
          Obstacle o;
          const std::string kind = obs[i]["kind"] ? obs[i]["kind"].as<std::string>() : "";
          if (kind == "ground") o.kind = Obstacle::Kind::kGround;
          else if (kind == "aerial") o.kind = Obstacle::Kind::kAerial;
          else p->add(at, "kind must be 'ground' or 'aerial'");
          if (!obs[i]["start"] || !obs[i]["end"] || !obs[i]["height"]) p->add(at, "needs start, end and height");
          o.start = obs[i]["start"] ? obs[i]["start"].as<double>() : 0;
          o.end = obs[i]["end"] ? obs[i]["end"].as<double>() : 0;
          o.height = obs[i]["height"] ? obs[i]["height"].as<double>() : 0;
          if (!ts.task.addObstacle(o)) p->add(at, "more than " + std::to_string(kMaxObstacles) + " obstacles");
        }
      }
    }
    double factor = n["budget_factor"] ? n["budget_factor"].as<double>() : 1.0;
    if (!(factor > 0) || !std::isfinite(factor)) p->add(where, "budget_factor must be > 0"), factor = 1;
    ts.budget = std::max(1L, std::lround(spec.budget * factor));
    ts.solver = n["solver"] ? n["solver"].as<std::string>() : spec.solver;
  } catch (const YAML::Exception& e) {
    p->add(where, std::string("wrong type: ") + e.what());
  }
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

LibrarySpec parseLibrarySpec(const std::string& yaml_text, const std::string& what) {
  YAML::Node root;
  try {
    root = YAML::Load(yaml_text);
  } catch (const YAML::Exception& e) {
    throw ConfigError(what + ": not valid YAML: " + e.what());
  }
  if (!root.IsMap() || !root["format"] || root["format"].as<std::string>() != "jump_library_spec")
    throw ConfigError(what + ": not a library spec (format: jump_library_spec missing)");
  Problems p;
  checkKeys(root, {"format", "version", "name", "robot", "planner_config", "solver", "budget", "seed", "groups", "tasks"},
            "spec", &p);
  LibrarySpec spec;
  try {
    if (!root["version"] || root["version"].as<int>() != 1) p.add("spec", "version must be 1");
    spec.name = root["name"] ? root["name"].as<std::string>() : "";
    if (!validId(spec.name)) p.add("spec", "needs a 'name' of letters, digits, '_', '-', '.'");
    spec.robot_path = resolveConfigPath(root["robot"] ? root["robot"].as<std::string>() : "robot/mini_cheetah.yaml");
    spec.planner_config_path =
        resolveConfigPath(root["planner_config"] ? root["planner_config"].as<std::string>() : "planner/default.yaml");
    spec.solver = root["solver"] ? root["solver"].as<std::string>() : "lshade";
    spec.budget = root["budget"] ? root["budget"].as<long>() : 0;
    if (spec.budget < 1) p.add("spec", "budget (evaluations per task) must be >= 1");
    spec.seed = root["seed"] ? root["seed"].as<uint64_t>() : 1;
  } catch (const YAML::Exception& e) {
    p.add("spec", std::string("wrong type: ") + e.what());
  }
  if (const YAML::Node groups = root["groups"]) {
    std::set<std::string> names;
    for (size_t i = 0; i < groups.size(); ++i) {
      const std::string where = "groups[" + std::to_string(i) + "]";
      GroupSpec g = readGroup(groups[i], where, &p);
      if (!g.name.empty() && !names.insert(g.name).second) p.add(where, "duplicate group name '" + g.name + "'");
      if (p.list.empty()) expandGroup(g, spec, &spec.tasks);
    }
  }
  if (const YAML::Node tasks = root["tasks"])
    for (size_t i = 0; i < tasks.size(); ++i)
      spec.tasks.push_back(readListedTask(tasks[i], spec, "tasks[" + std::to_string(i) + "]", &p));
  if (spec.tasks.empty() && p.list.empty()) p.add("spec", "no tasks (give 'groups' and/or 'tasks')");
  // Every generated task must be valid and its id unique.
  std::set<std::string> ids;
  for (const LibraryTaskSpec& t : spec.tasks) {
    if (!ids.insert(t.id).second) p.add("task '" + t.id + "'", "duplicate id");
    const std::string why = validateTask(t.task);
    if (!why.empty()) p.add("task '" + t.id + "'", "invalid task (" + describeTask(t.task) + "): " + why);
  }
  if (!p.list.empty()) {
    std::string msg = what + ": " + std::to_string(p.list.size()) + " problem(s):";
    for (const auto& s : p.list) msg += "\n  " + s;
    throw ConfigError(msg);
  }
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
