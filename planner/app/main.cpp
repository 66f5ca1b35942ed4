// jump_planner: offline planning of quadruped jumps (plan), the solver study (compare) and the
// pre-motion library (library, select, merge). Each sub-command parses its own options (CLI11 through
// jump_cli: README "Command line"); this level picks the sub-command.
#include <cstdio>
#include <exception>
#include <string>
#include <vector>

#include "commands.h"
#include "jump_cli/cli.h"

int main(int argc, char** argv) {
  using namespace jump::planner::app;
  CLI::App app{"Offline planning of quadruped jumps and the pre-motion library (docs/planner.md, docs/library.md).",
               "jump_planner"};
  app.require_subcommand(1, 1);
  struct Command {
    const char* name;
    const char* help;
    int (*run)(int, char**);
  };
  const Command commands[] = {
      {"plan", "plan one jump (jump_planner plan --help)", runPlanCommand},
      {"compare", "run solvers on a task suite and tabulate them", runCompareCommand},
      {"library", "build a pre-motion library from a spec", runLibraryCommand},
      {"select", "choose a library trajectory for a task", runSelectCommand},
      {"merge", "merge library shards into one index", runMergeCommand},
  };
  for (const Command& c : commands) {
    // Everything after the sub-command's name is its own: it parses it (with its own --help).
    app.add_subcommand(c.name, c.help)->prefix_command()->set_help_flag();
  }
  // This level takes a sub-command, --help or --version; what follows the sub-command is left to it.
  if (const int rc = jump::cli::parse(app, argc, argv); rc >= 0) return rc;
  for (const Command& c : commands) {
    if (!app.got_subcommand(c.name)) continue;
    try {
      // The sub-command sees argv shifted by one: argv[0] is its name.
      return c.run(argc - 1, argv + 1);
    } catch (const std::exception& e) {
      std::fprintf(stderr, "jump_planner %s: error: %s\n", c.name, e.what());
      return jump::cli::kExitFailure;
    }
  }
  return jump::cli::kExitUsage;
}
