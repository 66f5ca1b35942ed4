#pragma once
// Sub-commands of jump_planner; each lives in its own file and returns the process exit code.
namespace jump::planner::app {
int runPlanCommand(int argc, char** argv);     // plan_command.cpp
int runCompareCommand(int argc, char** argv);  // compare_command.cpp
int runLibraryCommand(int argc, char** argv);  // library_commands.cpp
int runSelectCommand(int argc, char** argv);   // library_commands.cpp
int runMergeCommand(int argc, char** argv);    // library_commands.cpp
}  // namespace jump::planner::app
