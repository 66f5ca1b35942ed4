// Stand-in for Cheetah-Software user/MIT_Controller/MIT_UserParameters.h, with the four jump_* parameters
// docs/plugin.md adds (and their lines in config/mit-user-parameters.yaml).
#ifndef PROJECT_MITUSERPARAMETERS_H
#define PROJECT_MITUSERPARAMETERS_H
#include "ControlParameters/ControlParameters.h"

class MIT_UserParameters : public ControlParameters {
 public:
  MIT_UserParameters()
      : ControlParameters("user-parameters"),
        INIT_PARAMETER(cmpc_gait),
        INIT_PARAMETER(test_param),
        INIT_PARAMETER(jump_family),
        INIT_PARAMETER(jump_distance),
        INIT_PARAMETER(jump_rotation),
        INIT_PARAMETER(jump_landing_height) {}

  DECLARE_PARAMETER(double, cmpc_gait)
  DECLARE_PARAMETER(double, test_param)
  // FSM_State_OptimalJump (docs/plugin.md): the task of the next jump.
  DECLARE_PARAMETER(double, jump_family)          // jump::JumpFamily: 0 front jump, 1 rear, ..., 6 back flip
  DECLARE_PARAMETER(double, jump_distance)        // m along the family's axis
  DECLARE_PARAMETER(double, jump_rotation)        // rad about the family's axis
  DECLARE_PARAMETER(double, jump_landing_height)  // m
};
#endif  // PROJECT_MITUSERPARAMETERS_H
