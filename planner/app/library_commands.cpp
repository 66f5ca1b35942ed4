// Placeholder until its owner lands the real commands.
#include <cstdio>

#include "commands.h"

namespace jump::planner::app {
int runLibraryCommand(int, char**) { return std::fprintf(stderr, "not built yet\n"), 2; }
int runSelectCommand(int, char**) { return std::fprintf(stderr, "not built yet\n"), 2; }
int runMergeCommand(int, char**) { return std::fprintf(stderr, "not built yet\n"), 2; }
}  // namespace jump::planner::app
