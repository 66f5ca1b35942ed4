// jump_planner: offline planning of quadruped jumps (plan), the solver study (compare) and the
// pre-motion library (library, select, merge).
#include <cstdio>
#include <cstring>
#include <exception>

#include "commands.h"

namespace {
void usage() {
  std::fprintf(stderr,
               "usage: jump_planner <command> [options]\n"
               "  plan      plan one jump (see jump_planner plan --help)\n"
               "  compare   run solvers on a task suite and tabulate them\n"
               "  library   build a pre-motion library from a spec\n"
               "  select    choose a library trajectory for a task\n"
               "  merge     merge library shards into one index\n");
}
}  // namespace

int main(int argc, char** argv) {
  using namespace jump::planner::app;
  if (argc < 2 || !std::strcmp(argv[1], "--help") || !std::strcmp(argv[1], "-h")) {
    usage();
    return argc < 2 ? 2 : 0;
  }
  const char* cmd = argv[1];
  try {
    // Each sub-command sees argv shifted by one: argv[0] is the command name.
    if (!std::strcmp(cmd, "plan")) return runPlanCommand(argc - 1, argv + 1);
    if (!std::strcmp(cmd, "compare")) return runCompareCommand(argc - 1, argv + 1);
    if (!std::strcmp(cmd, "library")) return runLibraryCommand(argc - 1, argv + 1);
    if (!std::strcmp(cmd, "select")) return runSelectCommand(argc - 1, argv + 1);
    if (!std::strcmp(cmd, "merge")) return runMergeCommand(argc - 1, argv + 1);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "jump_planner %s: error: %s\n", cmd, e.what());
    return 1;
  }
  std::fprintf(stderr, "jump_planner: unknown command '%s'\n", cmd);
  usage();
  return 2;
}
