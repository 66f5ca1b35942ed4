#pragma once
// Closed-loop refinement of a planned trajectory: a few plan parameters are tuned with the
// MuJoCo rollout (controller in the loop) as the fitness, for entries whose SRB-feasible plan does not
// land in the multibody simulation. The refined trajectory is a new file; the planner's stays untouched.
//
// Parameters (all 0 = the plan as it is):
//   push_scale       feed-forward torque of the whole push scaled by (1 + p): more/less momentum
//   last_pair_scale  feed-forward of the two-feet phase scaled by (1 + p): rotation overshoot for flips
//   takeoff_shift    s; the push is time-stretched so that take-off moves by p (late/early lift-off)
//   landing_hip      rad added to the hip references of the last 40 % of the planned flight (front legs +p,
//                    rear legs +p as well: feet ahead in the direction of travel for p > 0)
//   push_lean        rad added to every hip reference through the push (sagittal families only: front/rear
//                    jumps, front/back flips). With the feet planted the stiff stance PD turns it into a hip
//                    torque of about kp p, a horizontal push: p < 0 drives B forward, p > 0 backward. It
//                    steers the horizontal take-off velocity, which none of the three push parameters above
//                    does without also changing the height and the rotation (front_flip_000 of the small
//                    library left 0.12 m/s too fast backwards: -0.02..-0.04 rad lands it, docs/results.md).
#include <functional>
#include <string>

#include "jump/jump_task.h"
#include "jump/library_index.h"
#include "jump/trajectory.h"
#include "jump_sim/certification.h"
#include "jump_sim/jump_run.h"

namespace jump::sim {

struct RefineParams {
  double push_scale = 0, last_pair_scale = 0, takeoff_shift = 0, landing_hip = 0, push_lean = 0;
};

struct RefineOptions {
  int max_rollouts = 40;
  double push_scale_range = 0.25, last_pair_scale_range = 0.3, takeoff_shift_range = 0.04, landing_hip_range = 0.4;
  double push_lean_range = 0.06;  // searched for sagittal families only (front/rear jumps, front/back flips)
  RunOptions run;
};

struct RefineResult {
  RefineParams params;
  Trajectory trajectory;          // the refined plan
  JumpMetrics before, after;
  double fitness_before = 0, fitness_after = 0;
  int rollouts = 0;
};

// Applies `p` to `plan` (the parameters above). Frames keep the plan's rate; times and phases follow.
Trajectory applyRefinement(const Trajectory& plan, const RefineParams& p);
// The index record of an entry that now plays the refined trajectory `refined`, stored as `file` (relative to
// the library): its file, and its energy becomes the refined trajectory's own (trajectoryEnergy, the planner's
// integral), since the refinement changes torques and timing. The design stays the planner's, the one refined.
void adoptRefinedTrajectory(const std::string& file, const Trajectory& refined, LibraryEntry* entry);
// Lower is better; 0 only for a success with zero errors. Failures cost at least 10.
double refinementFitness(const JumpMetrics& m);
// Deterministic pattern search over the parameters (push_lean last, sagittal families only), starting from the
// plan (params 0), stopping at max_rollouts or once a success has been found and a step no longer improves it.
RefineResult refineTrajectory(const RobotModel& robot, const SimConfig& config, const JumpTask& task,
                              const Trajectory& plan, const ControllerFactory& factory,
                              const RefineOptions& options);

}  // namespace jump::sim
