#pragma once
// Command-line task flags shared by the sim's tools, and the paper's showcase tasks.
//   --family NAME --distance M --rotation RAD --landing-height M --landing-start M
//   --obstacle ground|aerial:START:END:HEIGHT (repeatable; extents along the family's axis)
//   --preset back_flip | left_flip_over_27cm | window_30cm | desk_27cm (jump/showcase_tasks.h)
#include <string>
#include <vector>

#include "jump/jump_task.h"

namespace jump::sim {

// Names of the presets.
const std::vector<std::string>& presetNames();
// False when `name` is unknown.
bool presetTask(const std::string& name, JumpTask* task);

// Builds a task from flag values (empty strings = not given). The family's defaults fill what is missing.
// Returns "" or the list of problems (unknown family, bad numbers, bad obstacle syntax, invalid task).
std::string taskFromFlags(const std::string& preset, const std::string& family, const std::string& distance,
                          const std::string& rotation, const std::string& landing_height,
                          const std::string& landing_start, const std::vector<std::string>& obstacles,
                          JumpTask* task);

}  // namespace jump::sim
