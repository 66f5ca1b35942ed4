// Stand-in for Cheetah-Software common/include/ControlParameters/RobotParameters.h (the members the FSM
// states read).
#ifndef PROJECT_ROBOTPARAMETERS_H
#define PROJECT_ROBOTPARAMETERS_H
#include "ControlParameters/ControlParameters.h"

class RobotControlParameters : public ControlParameters {
 public:
  RobotControlParameters()
      : ControlParameters("robot-parameters"),
        INIT_PARAMETER(control_mode),
        INIT_PARAMETER(controller_dt),
        INIT_PARAMETER(use_rc),
        INIT_PARAMETER(cheater_mode) {}

  DECLARE_PARAMETER(double, control_mode)
  DECLARE_PARAMETER(double, controller_dt)
  DECLARE_PARAMETER(s64, use_rc)
  DECLARE_PARAMETER(s64, cheater_mode)
};
#endif  // PROJECT_ROBOTPARAMETERS_H
