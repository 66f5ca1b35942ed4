#pragma once
// A stop sent during a jump, in MuJoCo, through the controller process (jump_ctrl's ControllerProcess over an
// in-process LCM, memq://): the shared runner of sim_fsm_test_stop_during_jump and the study program
// sim_stop_study (docs/controller.md, "Stops during a jump").
//
// Policies:
//   kShipped        an fsm_command (passive or damping) published on the fsm_command channel, handled as jump_ctrl
//                   handles it: what the controller does with a stop (latched until the landing ends, then damping)
//   kDampingAtOnce  a fault at that tick (the back end's read fails once): the controller damps at once, as it
//                   does for every fault
//   kPassiveAtOnce  that fault, then an fsm_command passive the next tick (damping -> passive is allowed): limp
//                   1-2 ms after the stop
#include <string>

#include "jump/jump_task.h"
#include "jump/robot_model.h"
#include "jump/trajectory.h"
#include "jump_fsm/jump_controller_enums.h"
#include "jump_sim/sim_config.h"

namespace jump::sim::stoptest {

enum class StopPhase { kNone, kBlend, kStance, kFlight, kLanding };
enum class StopPolicy { kShipped, kDampingAtOnce, kPassiveAtOnce };
const char* phaseName(StopPhase p);
const char* policyName(StopPolicy p);

struct StopRunOptions {
  StopPhase phase = StopPhase::kFlight;
  StopPolicy policy = StopPolicy::kShipped;
  fsm::ControlMode stop_mode = fsm::ControlMode::kPassive;  // what kShipped sends
  double time_after_stop = 3.5;  // s of robot time simulated after the stop (no stop: after the jump started)
};

struct StopOutcome {
  bool stop_sent = false;
  double stop_time = 0;            // s since the jump state was entered
  std::string stage_at_stop;       // jump stage when the stop was sent
  bool stop_latched_reported = false;  // a jump_status message said stop_latched while the jump ran
  bool passive_seen = false;       // the FSM was in PASSIVE at any tick after the stop
  std::string final_state;         // FSM state at the end
  std::string fault;               // at the end
  unsigned jumps_completed = 0;
  // The plant (ground truth), from the stop on:
  double final_height = 0;         // m, z of B at the end
  double final_tilt = 0;           // rad, angle of B's z axis from the vertical at the end
  double max_ground_force = 0;     // N, largest total vertical force of the world on the robot (control ticks)
  double max_non_foot_force = 0;   // N, largest force on a robot geom other than a foot
  int forbidden_contacts = 0;      // onsets (non-foot geom on the world, self contact, foot on an obstacle)
  std::string first_forbidden;     // "trunk/ground", ...
  double first_forbidden_time = -1;   // s after the stop
  double first_forbidden_speed = 0;   // m/s, speed of B at that onset (a fall vs. settling down in damping)
  double weight = 0;               // N, m g (to read the forces against)
  // s after the stop at which the jump state ended its landing (landed, settled, its standing check passed:
  // jumps_completed counts it) with nothing but the feet having touched anything since the stop; -1: never
  // (the jump did not land, or something else touched first). A stop carried out as damping lowers the robot
  // from there, as a stop from a stand does.
  double rest_time = -1;
  double rest_speed = 0;           // m/s, speed of B at that moment
  bool landedOnFeet() const { return rest_time >= 0; }
};

StopOutcome runStopDuringJump(const RobotModel& robot, const SimConfig& sim, const JumpTask& task,
                              const Trajectory& plan, const StopRunOptions& options);

}  // namespace jump::sim::stoptest
