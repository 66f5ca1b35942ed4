#include "jump/jump_task_yaml.h"

#include <string>

namespace jump {
namespace {

// Positions and extents of a task in metres and radians: finite, any sign (validateTask judges them).
constexpr double kAnyLength = 1e6;

}  // namespace

bool readTaskFields(YamlFieldReader& r, const YAML::Node& map, JumpTask* task) {
  const std::string family = r.text(map, "family");
  const auto f = familyFromName(family);
  if (!f) {
    if (r.has(map, "family")) r.error(r.name(map, "family") + ": unknown family '" + family + "'");
    for (const char* key : kTaskFieldKeys) r.has(map, key);  // known keys of a refused task
    return false;
  }
  JumpTask t = defaultTask(*f);
  if (r.has(map, "distance")) t.distance = r.scalar(map, "distance", -kAnyLength, kAnyLength);
  if (r.has(map, "rotation")) t.rotation = r.scalar(map, "rotation", -kAnyLength, kAnyLength);
  if (r.has(map, "landing_height")) t.landing_height = r.scalar(map, "landing_height", -kAnyLength, kAnyLength);
  if (r.has(map, "landing_surface_start"))
    t.landing_surface_start = r.scalar(map, "landing_surface_start", -kAnyLength, kAnyLength);
  readObstacles(r, map, &t);
  *task = t;
  return true;
}

void readObstacles(YamlFieldReader& r, const YAML::Node& map, JumpTask* task) {
  if (!r.has(map, "obstacles")) return;
  const YAML::Node list = r.sequence(map, "obstacles");
  for (size_t i = 0; list && i < list.size(); ++i) {
    const YAML::Node n = r.element(list, i);
    if (!n) continue;
    Obstacle o;
    if (r.has(n, "kind") && r.choice(n, "kind", {"ground", "aerial"}) == "aerial") o.kind = Obstacle::Kind::kAerial;
    o.start = r.scalar(n, "start", -kAnyLength, kAnyLength);
    o.end = r.scalar(n, "end", -kAnyLength, kAnyLength);
    o.height = r.scalar(n, "height", -kAnyLength, kAnyLength);
    if (!task->addObstacle(o))
      r.error(r.path(n) + ": more than " + std::to_string(kMaxObstacles) + " obstacles");
  }
}

}  // namespace jump
