#pragma once
// The showcase tasks live in common (jump/showcase_tasks.h) so that every tool shares them; these are the
// planner's names for them.
#include "jump/showcase_tasks.h"

namespace jump::planner {

inline std::optional<JumpTask> presetTask(const std::string& name) { return showcaseTask(name); }
inline std::vector<std::string> presetNames() { return showcaseTaskNames(); }

}  // namespace jump::planner
