// The library spec loader (jump_planner library build's task list: groups, grids, presets).
#include <cstddef>
#include <cstdint>
#include <string>

#include "jump_planner/library_spec.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const jump::planner::LibrarySpec spec = jump::planner::parseLibrarySpec(text, "fuzz");
    (void)spec;
  } catch (const std::exception&) {
    // Refused.
  }
  return 0;
}
