#pragma once
// A jump task written out in a YAML map, as the config files that list tasks have it (study suites, library
// specs): family (required), distance, rotation, landing_height, landing_surface_start (each optional: the
// family's defaults, docs/planner.md) and obstacles, a list of {kind: ground | aerial (default ground), start,
// end, height}.
#include <yaml-cpp/yaml.h>

#include <array>

#include "jump/jump_task.h"
#include "jump/yaml_fields.h"

namespace jump {

// The keys readTaskFields reads (a preset task, which fixes the whole task, takes none of them).
constexpr std::array<const char*, 6> kTaskFieldKeys = {"family",         "distance",
                                                       "rotation",       "landing_height",
                                                       "landing_surface_start", "obstacles"};

// Reads the task of `map` into `task`; false (and the problem reported to `r`) when its family is missing or
// unknown, the task then left as it was. Not validated (validateTask).
bool readTaskFields(YamlFieldReader& r, const YAML::Node& map, JumpTask* task);
// Adds the obstacles of `map`'s optional list "obstacles" to `task` (readTaskFields reads them so too).
void readObstacles(YamlFieldReader& r, const YAML::Node& map, JumpTask* task);

}  // namespace jump
