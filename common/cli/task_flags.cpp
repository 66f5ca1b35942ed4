#include "jump_cli/task_flags.h"

#include <sstream>

#include "jump/showcase_tasks.h"
#include "jump_cli/cli.h"

namespace jump::cli {

bool TaskFlags::any() const {
  return !preset.empty() || !family.empty() || distance || rotation || landing_height || landing_surface_start ||
         !ground_obstacles.empty() || !aerial_obstacles.empty();
}

std::vector<std::string> familyNames() {
  std::vector<std::string> names;
  for (int i = 0; i < kNumFamilies; ++i) names.push_back(familyName(static_cast<JumpFamily>(i)));
  return names;
}

std::vector<std::string> presetNames() { return showcaseTaskNames(); }

void addTaskFlags(CLI::App& app, TaskFlags* f) {
  app.add_option("--preset", f->preset, "a showcase task: " + joinNames(presetNames()) + " (no other task flag with it)")
      ->check(oneOf(presetNames(), "preset"))
      ->group("Task");
  app.add_option("--family", f->family, "motion family: " + joinNames(familyNames()))
      ->check(oneOf(familyNames(), "family"))
      ->group("Task");
  app.add_option("--distance", f->distance, "signed landing distance along the family's axis (m; default: the family's)")
      ->group("Task");
  app.add_option("--rotation", f->rotation, "rotation about the family's axis (rad; default: the family's)")
      ->group("Task");
  app.add_option("--landing-height", f->landing_height, "height of the landing surface, a desk (m; default 0)")
      ->group("Task");
  app.add_option("--landing-surface-start", f->landing_surface_start,
                 "where the raised landing surface begins along the axis (m; needs --landing-height > 0)")
      ->group("Task");
  app.add_option("--ground-obstacle", f->ground_obstacles, "START,END,HEIGHT of a ground obstacle (m), repeatable")
      ->allow_extra_args(false)
      ->group("Task");
  app.add_option("--aerial-obstacle", f->aerial_obstacles,
                 "START,END,HEIGHT (its lower edge) of an aerial obstacle (m), repeatable")
      ->allow_extra_args(false)
      ->group("Task");
  addRenamedOption(app, "--landing-start", "--landing-surface-start");
  addRenamedOption(app, "--surface-start", "--landing-surface-start");
  addRenamedOption(app, "--obstacle", "--ground-obstacle START,END,HEIGHT / --aerial-obstacle START,END,HEIGHT");
}

Obstacle parseObstacle(const std::string& text, Obstacle::Kind kind, const std::string& flag) {
  std::vector<std::string> parts;
  std::stringstream ss(text);
  std::string part;
  while (std::getline(ss, part, ',')) parts.push_back(part);
  if (!text.empty() && text.back() == ',') parts.push_back("");
  if (parts.size() != 3) throw UsageError(flag + " '" + text + "' must be START,END,HEIGHT (m)");
  Obstacle o;
  o.kind = kind;
  o.start = parseReal(parts[0], flag + " " + text);
  o.end = parseReal(parts[1], flag + " " + text);
  o.height = parseReal(parts[2], flag + " " + text);
  return o;
}

JumpTask taskFromFlags(const TaskFlags& f) {
  if (!f.preset.empty()) {
    TaskFlags rest = f;
    rest.preset.clear();
    if (rest.any()) throw UsageError("--preset fixes the whole task: give no other task flag with it");
    const auto p = showcaseTask(f.preset);
    if (!p) throw UsageError("unknown preset '" + f.preset + "' (known: " + joinNames(presetNames()) + ")");
    return *p;
  }
  if (f.family.empty()) throw UsageError("no task: give --family (or --preset)");
  const auto family = familyFromName(f.family);
  if (!family) throw UsageError("unknown family '" + f.family + "' (known: " + joinNames(familyNames()) + ")");
  JumpTask t = defaultTask(*family);
  if (f.distance) t.distance = *f.distance;
  if (f.rotation) t.rotation = *f.rotation;
  if (f.landing_height) t.landing_height = *f.landing_height;
  if (f.landing_surface_start) {
    if (!(t.landing_height > 0)) throw UsageError("--landing-surface-start needs a --landing-height above 0");
    t.landing_surface_start = *f.landing_surface_start;
  }
  auto add = [&](const std::vector<std::string>& specs, Obstacle::Kind kind, const char* flag) {
    for (const auto& s : specs)
      if (!t.addObstacle(parseObstacle(s, kind, flag)))
        throw UsageError("at most " + std::to_string(kMaxObstacles) + " obstacles");
  };
  add(f.ground_obstacles, Obstacle::Kind::kGround, "--ground-obstacle");
  add(f.aerial_obstacles, Obstacle::Kind::kAerial, "--aerial-obstacle");
  const std::string why = validateTask(t);
  if (!why.empty()) throw UsageError("invalid task: " + why);
  return t;
}

}  // namespace jump::cli
