#pragma once
// What the closed-loop runner needs from a controller: ticks, a stand-up request, a jump request and a
// little status. Two implementations: the project's controller (jump::fsm::JumpController, adapter in
// sim/fsm/, built when fsm_states provides it) and PlaybackController (playback_controller.h), the sim's
// own minimal tracker used for tests and when the FSM is not built.
#include <string>

#include "jump/jump_task.h"
#include "jump/robot_bridge.h"

namespace jump::sim {

enum class LoopStage : int { kStanding = 0, kJumping = 1, kLanded = 2, kFault = 3 };

class LoopController {
 public:
  virtual ~LoopController() = default;
  virtual std::string name() const = 0;
  virtual double dt() const = 0;  // s, control period
  // One control tick: sensors in, commands out (always fully written).
  virtual void tick(const RobotSensors& sensors, bool sensors_ok, JointCommands* commands) = 0;
  // Robot lying or standing at rest: get to the stand. False + why when refused.
  virtual bool standUp(std::string* why) = 0;
  // Standing quietly: a jump would be accepted now.
  virtual bool readyToJump() const = 0;
  virtual bool requestJump(const JumpTask& task, std::string* why) = 0;
  virtual LoopStage stage() const = 0;
  virtual std::string fault() const = 0;         // "" when none
  virtual std::string detail() const { return ""; }  // sub-stage name for logs
  // Measured touchdown time since the jump's first planned frame (< 0 until detected).
  virtual double touchdownTime() const = 0;
  // Back-end time at which the first planned frame started playing (< 0 until then).
  virtual double planStartTime() const = 0;
};

}  // namespace jump::sim
