// Placeholder until its owner lands the real command.
#include <cstdio>

#include "commands.h"

namespace jump::planner::app {
int runPlanCommand(int, char**) {
  std::fprintf(stderr, "not built yet\n");
  return 2;
}
}  // namespace jump::planner::app
