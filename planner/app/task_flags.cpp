#include "task_flags.h"

#include <cmath>
#include <sstream>
#include <stdexcept>

#include "jump_planner/presets.h"

namespace jump::planner::app {
namespace {

Obstacle parseObstacle(const std::string& text, Obstacle::Kind kind, const char* flag) {
  std::stringstream ss(text);
  std::string part;
  std::vector<double> v;
  while (std::getline(ss, part, ',')) {
    try {
      size_t used = 0;
      const double d = std::stod(part, &used);
      if (used != part.size() || !std::isfinite(d)) throw std::invalid_argument("");
      v.push_back(d);
    } catch (const std::exception&) {
      throw std::invalid_argument(std::string(flag) + " '" + text + "': '" + part + "' is not a number");
    }
  }
  if (v.size() != 3) throw std::invalid_argument(std::string(flag) + " '" + text + "' must be START,END,HEIGHT (m)");
  Obstacle o;
  o.kind = kind;
  o.start = v[0];
  o.end = v[1];
  o.height = v[2];
  return o;
}

}  // namespace

void addTaskFlags(CLI::App& app, TaskFlags* f) {
  f->family_opt = app.add_option("--family", f->family, "motion family: front_jump, rear_jump, left_jump, right_jump, "
                                                        "yaw_spin, front_flip, back_flip, left_flip, right_flip");
  f->distance_opt = app.add_option("--distance", f->distance, "signed landing distance along the family's axis (m)");
  f->rotation_opt = app.add_option("--rotation", f->rotation, "rotation about the family's axis (rad)");
  f->height_opt = app.add_option("--landing-height", f->landing_height, "height of the landing surface (m)");
  f->start_opt = app.add_option("--landing-surface-start", f->landing_surface_start,
                                "where the raised landing surface begins along the axis (m)");
  app.add_option("--ground-obstacle", f->ground_obstacles, "START,END,HEIGHT of a ground obstacle (m), repeatable")
      ->allow_extra_args(false);
  app.add_option("--aerial-obstacle", f->aerial_obstacles, "START,END,HEIGHT (lower edge) of an aerial obstacle (m), repeatable")
      ->allow_extra_args(false);
  f->preset_opt = app.add_option("--preset", f->preset, "showcase task: back_flip, left_flip_over_27cm, window_30cm, desk_27cm");
}

JumpTask taskFromFlags(const TaskFlags& f) {
  JumpTask t;
  const bool has_preset = f.preset_opt && f.preset_opt->count() > 0;
  if (has_preset) {
    const bool other = (f.family_opt && f.family_opt->count()) || (f.distance_opt && f.distance_opt->count()) ||
                       (f.rotation_opt && f.rotation_opt->count()) || (f.height_opt && f.height_opt->count()) ||
                       (f.start_opt && f.start_opt->count()) || !f.ground_obstacles.empty() ||
                       !f.aerial_obstacles.empty();
    if (other) throw std::invalid_argument("--preset fixes the whole task: give no other task flag with it");
    const auto p = presetTask(f.preset);
    if (!p) {
      std::string known;
      for (const auto& n : presetNames()) known += (known.empty() ? "" : ", ") + n;
      throw std::invalid_argument("unknown preset '" + f.preset + "' (known: " + known + ")");
    }
    return *p;
  }
  if (!f.family_opt || !f.family_opt->count()) throw std::invalid_argument("--family (or --preset) is required");
  const auto fam = familyFromName(f.family);
  if (!fam) throw std::invalid_argument("unknown family '" + f.family + "'");
  t = defaultTask(*fam);
  if (f.distance_opt && f.distance_opt->count()) t.distance = f.distance;
  if (f.rotation_opt && f.rotation_opt->count()) t.rotation = f.rotation;
  t.landing_height = f.landing_height;
  t.landing_surface_start = f.landing_surface_start;
  if (f.start_opt && f.start_opt->count() && !(f.landing_height > 0))
    throw std::invalid_argument("--landing-surface-start needs a --landing-height above 0");
  for (const auto& g : f.ground_obstacles)
    if (!t.addObstacle(parseObstacle(g, Obstacle::Kind::kGround, "--ground-obstacle")))
      throw std::invalid_argument("at most " + std::to_string(kMaxObstacles) + " obstacles");
  for (const auto& a : f.aerial_obstacles)
    if (!t.addObstacle(parseObstacle(a, Obstacle::Kind::kAerial, "--aerial-obstacle")))
      throw std::invalid_argument("at most " + std::to_string(kMaxObstacles) + " obstacles");
  const std::string why = validateTask(t);
  if (!why.empty()) throw std::invalid_argument(why);
  return t;
}

}  // namespace jump::planner::app
