#pragma once
// The judge's decision at the end of a closed-loop run (jump_run.h "Success"): where and how the robot
// landed against the task's target, whether it stands, and the failure text naming every reason it fails.
#include <string>

#include "jump/jump_task.h"
#include "jump/robot_model.h"
#include "jump/trajectory.h"
#include "jump_sim/jump_run.h"
#include "jump_sim/mujoco_plant.h"

namespace jump::sim {

// Standing after the jump: four feet down, B's z axis within kStandMaxTilt of W's, B within
// kStandHeightTolerance of the stand height over the landing surface and slower than kStandMaxSpeed.
constexpr double kStandMaxTilt = 0.2;            // rad
constexpr double kStandHeightTolerance = 0.06;   // m
constexpr double kStandMaxSpeed = 0.15;          // m/s

// How the run ended, as the sequencing saw it.
struct RunEnd {
  bool landed = false;          // the controller reported landed or standing after the jump
  bool faulted = false;         // the controller is in its fault stage
  std::string stop_reason;      // why the run stopped early ("" = it ran to the end)
  std::string fault;            // the controller's fault when it stopped the run
};

// Fills the planned take-off and touchdown figures of `m` from `plan` (rotation about world axis `axis`).
void comparePlan(const Trajectory& plan, int axis, JumpMetrics* m);

// The final measurement and the decision: landing errors, stood_after, failure, success, success_tight.
// `final_state` is the plant's state at the end, `rotation` the continuous rotation about `axis`.
void judgeRun(const MujocoPlant& plant, const JumpTask& task, const RunOptions& opt, const PlantState& final_state,
              int axis, double rotation, const RunEnd& end, JumpMetrics* m);

}  // namespace jump::sim
