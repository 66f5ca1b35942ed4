#pragma once
// What planJump makes of a design: the 200 Hz trajectory of all 12 joints and the RK4 re-simulation.
#include "jump/trajectory.h"
#include "formulation/jump_problem.h"

namespace jump::planner {

// Frames at the configured rate from t = 0 to the planned touchdown T3 (the last frame is at T3).
Trajectory buildTrajectory(const TaskSetup& setup, const DecodedPlan& plan);

struct Resimulation {
  double landing_position_error_m = 0;     // |CoM(T3) re-simulated - target|
  double landing_orientation_error_rad = 0;  // rotation about the family's axis + any tilt off it
  double max_position_error_m = 0;         // at T1 and T2 against the plan's boundary states
};
// The SRB equations (RK4 on common's srbAccelerations, dt = final_dt) driven by the planned per-foot GRFs through the
// stance phases, then flight: ballistic translation and the composite-model rotation integrated by RK4.
Resimulation resimulate(const TaskSetup& setup, const DecodedPlan& plan);

}  // namespace jump::planner
