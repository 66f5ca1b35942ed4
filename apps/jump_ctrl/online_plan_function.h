#pragma once
// jump_ctrl's OnlinePlanFunction: the planner warm-started from the loaded library, the fast checks, and with
// the sim back end the MuJoCo judge (the same closed-loop run as sim_jump) before a plan may be played.
#include <string>

#include "jump/robot_model.h"
#include "jump/trajectory_library.h"
#include "jump_ctrl/online_planning.h"

namespace jump::fsm {

struct OnlinePlanSetup {
  RobotModel robot;
  const TrajectoryLibrary* library = nullptr;  // warm start; must outlive the planner
  long budget = 0;                             // evaluations, 0 = the planner config's
  std::string planner_config;                  // empty = config/planner/default.yaml
  bool judge = false;                          // run the MuJoCo judge (needs the sim back end in this build)
  std::string controller_config;               // the judge's controller (empty = the shipped one)
};

// Throws when the planner config cannot be read, or the judge is asked for without the sim back end.
OnlinePlanFunction makeOnlinePlanFunction(const OnlinePlanSetup& setup);

}  // namespace jump::fsm
