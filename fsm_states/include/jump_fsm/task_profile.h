#pragma once
// Task classes and their profiles: what a jump task's geometry changes in the jump state's flight and landing
// (docs/controller.md, "Task classes"). classifyTask puts every task in exactly one class; the controller config
// holds one profile per class (task_profiles in config/controller/controller.yaml).
#include <array>

#include "jump/jump_task.h"

namespace jump::fsm {

// In precedence order: a task belongs to the first class whose definition it meets. "Desk": landing_height > 0;
// "ground obstacle" / "bar": an obstacle of kind kGround / kAerial; "flip": front, back, left or right flip.
enum class TaskClass : int {
  kFlipOntoDesk = 0,       // flip_onto_desk: a flip landing on a desk (any obstacles)
  kFlipOverObstacle,       // flip_over_obstacle: a flip over a ground obstacle onto the ground (a bar allowed)
  kFlip,                   // flip: any other flip (onto the ground, no ground obstacle; a bar allowed)
  kJumpOntoDesk,           // jump_onto_desk: any other task landing on a desk (any obstacles)
  kJumpOverObstacle,       // jump_over_obstacle: front or rear jump over a ground obstacle (a bar allowed)
  kSideJumpOverObstacle,   // side_jump_over_obstacle: any other task with a ground obstacle (left, right jumps)
  kJumpUnderBar,           // jump_under_bar: any other task with a bar (bars only, onto the ground)
  kJump,                   // jump: the rest (no obstacle, onto the ground: plain jumps and yaw spins)
};
constexpr int kNumTaskClasses = 8;

// The config's name of the class ("flip_onto_desk", ...).
const char* taskClassName(TaskClass task_class);
TaskClass classifyTask(const JumpTask& task);

// The flight and landing choices of one class. Defaults: the plain jump's (no raise, no lead, posture from the
// config's landing_* fields, planned flight clock).
struct TaskProfile {
  // Flight reference: the plan's swing (the planner plans the tuck with the posture's composite inertia), or a
  // ramp into the configured tuck (tuck_front_q, tuck_rear_q).
  bool use_plan_flight = true;
  double attitude_lead_time = 0.0;        // s, landing posture placed for the attitude this far ahead (measured rate)
  // m (world z): feet of the trailing legs (hips rising with the measured rotation) held this much higher.
  double trailing_feet_raise = 0.0;
  // ... plus this fraction of their hip's drop below B at the predicted attitude, at most another raise.
  double trailing_feet_level_gain = 0.0;
  // The plan's touchdown joints as the landing posture (still re-placed by attitude and velocity) instead of
  // the configured one (landing_feet_at_stand_footprint or the hip offsets and knee).
  bool landing_posture_from_plan = false;
  // Flight reference on a clock that reaches the planned touchdown when the measured ballistic fall reaches the
  // planned touchdown height (flight_clock.h), instead of the planned flight time.
  bool flight_clock_from_measured_fall = false;
  // The plan's swing all the way to the planned touchdown, then its touchdown joints held until contact,
  // instead of the controller's untuck. Needs use_plan_flight (validateControllerConfig).
  bool untuck_from_plan = false;
};

using TaskProfiles = std::array<TaskProfile, kNumTaskClasses>;  // indexed by TaskClass

// Every class the default profile, the flip classes with the configured tuck (a config built in code).
TaskProfiles defaultTaskProfiles();

}  // namespace jump::fsm
