#pragma once
// What the controller computed in its last tick, for publishers and tests (Cheetah-Software names).
#include <array>

#include "jump/leg_types.h"
#include "jump/robot_bridge.h"

namespace jump::fsm {

struct ControllerData {
  std::array<LegControllerData, kNumLegs> legData{};        // measured leg state (hip frame)
  std::array<LegControllerCommand, kNumLegs> legCommand{};  // what the active state asked for
  JointCommands jointCommands{};                            // what went to the back end (after clamps)
  StateEstimate stateEstimate{};
  JointVector tauCommandEstimate{};  // Nm, Eq. 15 evaluated at the measured state, clamped (what the
                                     // motor will apply this tick if it runs the same PD law)
};

}  // namespace jump::fsm
