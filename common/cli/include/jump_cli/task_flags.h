#pragma once
// The task flags: one syntax for every program that takes a jumping task (jump_planner plan and select,
// sim_jump, jump_cmd jump; README "Command line"). The names follow the task's fields and the library spec's
// keys (docs/library.md):
//   --preset NAME                         a showcase task (jump/showcase_tasks.h); excludes the flags below
//   --family NAME                         front_jump, rear_jump, left_jump, right_jump, yaw_spin, front_flip,
//                                         back_flip, left_flip, right_flip (the family's defaults fill the rest)
//   --distance M --rotation RAD           along / about the family's axis
//   --landing-height M                    height of the landing surface (a desk)
//   --landing-surface-start M             where it begins along the axis (needs --landing-height > 0)
//   --ground-obstacle START,END,HEIGHT    repeatable (m along the axis; HEIGHT its top)
//   --aerial-obstacle START,END,HEIGHT    repeatable (HEIGHT its lower edge)
// Numbers are strict (jump_cli/cli.h): a NaN, an infinity or trailing text is bad usage (exit 2).
#include <CLI/CLI.hpp>

#include <optional>
#include <string>
#include <vector>

#include "jump/jump_task.h"

namespace jump::cli {

struct TaskFlags {
  std::string preset, family;
  std::optional<double> distance, rotation, landing_height, landing_surface_start;
  std::vector<std::string> ground_obstacles, aerial_obstacles;

  // Some task flag was given.
  bool any() const;
};

// Adds the task flags to `app` (and the old spellings, refused with the new names: --landing-start,
// --surface-start, --obstacle).
void addTaskFlags(CLI::App& app, TaskFlags* flags);
// The task the flags describe: the preset, or the family's defaults with what was given. Throws UsageError
// with the reason for an unknown name, a bad obstacle, a contradictory combination or an invalid task
// (validateTask).
JumpTask taskFromFlags(const TaskFlags& flags);
// "START,END,HEIGHT" (m) as an obstacle of `kind`; `flag` names it in the error.
Obstacle parseObstacle(const std::string& text, Obstacle::Kind kind, const std::string& flag);

std::vector<std::string> familyNames();
std::vector<std::string> presetNames();

}  // namespace jump::cli
