#pragma once
// Writes a closed-loop run next to its plan as CSV for the plotting scripts (scripts/plot_joints.py):
// one row per sample, time since the first planned frame, simulated and planned q / tau per joint, B's
// position, the continuous rotation about the family's axis, foot contacts; per foot the ground force (simulated
// and planned, W) and the sphere centre (W); the whole-robot CoM (W).
#include <string>

#include "jump/trajectory.h"
#include "jump_sim/jump_run.h"

namespace jump::sim {

// Throws std::runtime_error when the file cannot be written.
void writeRunCsv(const std::string& path, const RunLog& log, const Trajectory* plan);

}  // namespace jump::sim
