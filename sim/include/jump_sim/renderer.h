#pragma once
// Offscreen pictures of a closed-loop run (paper Fig. 7-9 style snapshot strips), headless: an EGL context
// on Mesa's surfaceless platform (EGL_PLATFORM=surfaceless), no window, no display server.
#include <string>
#include <vector>

#include "jump/jump_task.h"
#include "jump_sim/jump_run.h"
#include "jump_sim/mujoco_plant.h"

namespace jump::sim {

struct StripOptions {
  int frames = 8;          // snapshots in the strip
  int width = 320;         // px per snapshot
  int height = 320;        // px
  double start = -0.15;    // s relative to the first planned frame
  double end = -1;         // s relative to the first planned frame; < 0: planned touchdown + 0.35 s
};

// Renders `log` (recorded with RunOptions::record_rate_hz > 0) of a run of `task` as one PNG strip, with a
// fixed side camera (front view for frontal families). Throws std::runtime_error when no GL context can be
// made or the file cannot be written.
void renderSnapshotStrip(const RobotModel& robot, const SimConfig& config, const JumpTask& task,
                         const RunLog& log, double planned_touchdown, const StripOptions& options,
                         const std::string& png_path);

// Writes an 8-bit RGB image (rows top to bottom) as PNG.
void writePng(const std::string& path, int width, int height, const std::vector<unsigned char>& rgb);

}  // namespace jump::sim
