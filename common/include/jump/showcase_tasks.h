#pragma once
// The paper's showcase tasks with geometry chosen relative to the robot's footprint (docs/planner.md):
// the front toe stands about 0.20 m ahead of the CoM at the start, the rear knee sits about 0.15 m behind
// the rear hip (0.34 m behind the CoM) at landing, the outer toe about 0.14 m to the side of the CoM.
// One table for every tool (planner, library, simulator), so a preset name means one task everywhere.
#include <optional>
#include <string>
#include <vector>

#include "jump/jump_task.h"

namespace jump {

// "back_flip", "left_flip_over_27cm", "window_30cm", "desk_27cm".
std::optional<JumpTask> showcaseTask(const std::string& name);
std::vector<std::string> showcaseTaskNames();

}  // namespace jump
