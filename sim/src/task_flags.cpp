#include "jump_sim/task_flags.h"

#include <cmath>
#include <cstdlib>
#include <sstream>

namespace jump::sim {
namespace {

bool parseNumber(const std::string& text, double* out) {
  if (text.empty()) return false;
  char* end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  if (end != text.c_str() + text.size() || !std::isfinite(v)) return false;
  *out = v;
  return true;
}

}  // namespace

const std::vector<std::string>& presetNames() {
  static const std::vector<std::string> names = {"back_flip", "left_flip_27cm", "window_30cm", "desk_27cm"};
  return names;
}

bool presetTask(const std::string& name, JumpTask* t) {
  // The showcase tasks of config/library/small.yaml (paper section V, Fig. 1, 7-9).
  if (name == "back_flip") {
    *t = defaultTask(JumpFamily::kBackFlip);
    t->distance = 0.0;
    return true;
  }
  if (name == "left_flip_27cm" || name == "left_flip_over_27cm") {
    *t = defaultTask(JumpFamily::kLeftFlip);
    t->distance = 0.5;
    t->addObstacle({Obstacle::Kind::kGround, 0.22, 0.28, 0.27});
    return true;
  }
  if (name == "window_30cm") {
    *t = defaultTask(JumpFamily::kFrontJump);
    t->distance = 0.8;
    t->addObstacle({Obstacle::Kind::kGround, 0.30, 0.36, 0.30});
    t->addObstacle({Obstacle::Kind::kAerial, 0.30, 0.36, 0.75});
    return true;
  }
  if (name == "desk_27cm") {
    *t = defaultTask(JumpFamily::kFrontJump);
    t->distance = 0.55;
    t->landing_height = 0.27;
    t->landing_surface_start = 0.30;
    return true;
  }
  return false;
}

std::string taskFromFlags(const std::string& preset, const std::string& family, const std::string& distance,
                          const std::string& rotation, const std::string& landing_height,
                          const std::string& landing_start, const std::vector<std::string>& obstacles,
                          JumpTask* task) {
  std::ostringstream problems;
  JumpTask t;
  if (!preset.empty()) {
    if (!presetTask(preset, &t)) {
      problems << "unknown preset '" << preset << "' (";
      for (size_t i = 0; i < presetNames().size(); ++i) problems << (i ? ", " : "") << presetNames()[i];
      problems << "); ";
    }
  } else if (!family.empty()) {
    const auto f = familyFromName(family);
    if (!f) problems << "unknown family '" << family << "'; ";
    else t = defaultTask(*f);
  } else {
    problems << "no task: give --preset or --family; ";
  }
  auto number = [&](const std::string& text, const char* flag, double* out) {
    if (text.empty()) return;
    if (!parseNumber(text, out)) problems << flag << " '" << text << "' is not a number; ";
  };
  number(distance, "--distance", &t.distance);
  number(rotation, "--rotation", &t.rotation);
  number(landing_height, "--landing-height", &t.landing_height);
  number(landing_start, "--landing-start", &t.landing_surface_start);
  for (const auto& spec : obstacles) {
    std::vector<std::string> parts;
    std::stringstream ss(spec);
    std::string part;
    while (std::getline(ss, part, ':')) parts.push_back(part);
    Obstacle o;
    bool ok = parts.size() == 4 && (parts[0] == "ground" || parts[0] == "aerial") &&
              parseNumber(parts[1], &o.start) && parseNumber(parts[2], &o.end) && parseNumber(parts[3], &o.height);
    if (!ok) {
      problems << "--obstacle '" << spec << "' is not ground|aerial:START:END:HEIGHT; ";
      continue;
    }
    o.kind = parts[0] == "ground" ? Obstacle::Kind::kGround : Obstacle::Kind::kAerial;
    if (!t.addObstacle(o)) problems << "at most " << kMaxObstacles << " obstacles; ";
  }
  if (problems.str().empty()) {
    const std::string invalid = validateTask(t);
    if (!invalid.empty()) problems << invalid << "; ";
  }
  std::string p = problems.str();
  if (!p.empty()) {
    p.resize(p.size() - 2);
    return p;
  }
  *task = t;
  return "";
}

}  // namespace jump::sim
