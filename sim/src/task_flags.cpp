#include "jump_sim/task_flags.h"

#include "jump/showcase_tasks.h"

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
  static const std::vector<std::string> names = showcaseTaskNames();
  return names;
}

bool presetTask(const std::string& name, JumpTask* t) {
  // One table for every tool (common/include/jump/showcase_tasks.h); "left_flip_27cm" is an older alias.
  const auto task = showcaseTask(name == "left_flip_27cm" ? "left_flip_over_27cm" : name);
  if (!task) return false;
  *t = *task;
  return true;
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
