#pragma once
// A simple analytic four-feet hop (no optimiser): the body accelerates uniformly from the stand with the
// feet fixed on the ground (joints by IK, feed-forward tau = -J^T f with f = m (a + g) / 4 per foot), flies
// ballistically with the legs returning to the stand, lands. A planner-independent trajectory for the
// sim's tests, benchmark and smoke runs; not a substitute for the planner's optimal jumps.
#include "jump/jump_task.h"
#include "jump/robot_model.h"
#include "jump/trajectory.h"

namespace jump::sim {

struct HopSpec {
  double distance = 0.10;       // m forward (x); > 0
  double lift_velocity = 1.2;   // m/s vertical take-off speed
  double push_duration = 0.15;  // s
};

Trajectory makeHopTrajectory(const RobotModel& robot, const HopSpec& spec);
// The front_jump task the hop lands on.
JumpTask hopTask(const HopSpec& spec);

}  // namespace jump::sim
