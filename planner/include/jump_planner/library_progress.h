#pragma once
// The library build's progress bar: jump::ProgressBar (jump/progress_bar.h, shared with sim_jump --certify,
// --refine and jump_planner compare), with the library's labels by default.
#include "jump/progress_bar.h"

namespace jump::planner {
using ProgressBar = ::jump::ProgressBar;
}  // namespace jump::planner
