#pragma once
// A synthetic hop built from kinematics alone (no optimiser): constant-acceleration push with the feet fixed
// on the ground, ballistic flight with the legs swinging back to the stand, touchdown at stand height.
// Feed-forward torques from the push force (tau = J^T (-f), f = m (a + g) / 4 per foot, Eq. 14). A test
// fixture and demo library for `jump_ctrl --backend test` when no planner library is at hand; not a plan.
#include <string>

#include "jump/robot_model.h"
#include "jump/trajectory.h"
#include "jump/trajectory_library.h"

namespace jump::fsm {

struct SyntheticHopOptions {
  double forward_distance = 0.2;  // m, CoM displacement along x at touchdown
  double push_extension = 0.07;   // m, CoM rise during the push
  double push_duration = 0.15;    // s
  double frame_rate_hz = 200.0;
  double after_touchdown = 0.2;   // s of landing frames after the planned touchdown
};

Trajectory makeSyntheticHop(const RobotModel& model, const SyntheticHopOptions& options = SyntheticHopOptions());
// Entries for front jumps of the given distances (ids "synthetic_front_<cm>"), energy from |tau qd|.
TrajectoryLibrary makeSyntheticLibrary(const RobotModel& model, const std::vector<double>& distances = {0.1, 0.2, 0.3});
// Writes such a library (index.yaml + trajectory files) into `dir` (created if missing).
void writeSyntheticLibrary(const RobotModel& model, const std::string& dir,
                           const std::vector<double>& distances = {0.1, 0.2, 0.3});

}  // namespace jump::fsm
