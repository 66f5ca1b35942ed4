#pragma once
// Task flags shared by `jump_planner plan` and `jump_planner select`: --family, --distance, --rotation,
// --landing-height, --landing-surface-start, --ground-obstacle S,E,H (repeatable), --aerial-obstacle
// S,E,H (repeatable), --preset NAME.
#include <CLI/CLI.hpp>
#include <string>
#include <vector>

#include "jump/jump_task.h"

namespace jump::planner::app {

struct TaskFlags {
  std::string family;
  double distance = 0, rotation = 0, landing_height = 0, landing_surface_start = 0;
  std::vector<std::string> ground_obstacles, aerial_obstacles;
  std::string preset;
  // Which were given (CLI11 fills the options).
  CLI::Option *family_opt = nullptr, *distance_opt = nullptr, *rotation_opt = nullptr, *height_opt = nullptr,
              *start_opt = nullptr, *preset_opt = nullptr;
};

void addTaskFlags(CLI::App& app, TaskFlags* flags);
// The task the flags describe (family defaults for what is not given). Throws std::invalid_argument with
// the reason for a bad or contradictory combination.
JumpTask taskFromFlags(const TaskFlags& flags);

}  // namespace jump::planner::app
