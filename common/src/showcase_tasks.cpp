#include "jump/showcase_tasks.h"

#include <cmath>

namespace jump {

std::vector<std::string> showcaseTaskNames() { return {"back_flip", "left_flip_over_27cm", "window_30cm", "desk_27cm"}; }

std::optional<JumpTask> showcaseTask(const std::string& name) {
  JumpTask t;
  if (name == "back_flip") {
    // In place, one full turn nose-up and over (pitch -2 pi).
    t = defaultTask(JumpFamily::kBackFlip);
  } else if (name == "left_flip_over_27cm") {
    // Roll -2 pi to the left over a 27 cm wall 5 cm thick; its near face 0.20 m left of the CoM (6 cm
    // beyond the left toe); landing 0.50 m to the left puts the right knees and toes 0.36 m left of the
    // start, clear of the wall's far face plus margin.
    t = defaultTask(JumpFamily::kLeftFlip);
    t.distance = 0.50;
    t.addObstacle(Obstacle{Obstacle::Kind::kGround, 0.20, 0.25, 0.27});
  } else if (name == "window_30cm") {
    // Front jump through a window: a 30 cm wall 5 cm thick with a lintel 0.75 m up at the same place,
    // 0.28 m ahead (8 cm beyond the front toe); landing 0.75 m ahead puts the rear knees 0.41 m ahead.
    t = defaultTask(JumpFamily::kFrontJump);
    t.distance = 0.75;
    t.addObstacle(Obstacle{Obstacle::Kind::kGround, 0.28, 0.33, 0.30});
    t.addObstacle(Obstacle{Obstacle::Kind::kAerial, 0.28, 0.33, 0.75});
  } else if (name == "desk_27cm") {
    // Front jump onto a 27 cm desk whose edge is 0.30 m ahead (10 cm beyond the front toe); standing 0.55 m
    // ahead puts the rear feet 0.35 m ahead, 5 cm onto the desk. (0.60 m is out of reach under the planner's
    // touchdown bounds, <= 1.2 m/s forward: a plain 0.6 m front jump on flat ground is not feasible either;
    // docs/planner.md.)
    t = defaultTask(JumpFamily::kFrontJump);
    t.distance = 0.55;
    t.landing_height = 0.27;
    t.landing_surface_start = 0.30;
  } else {
    return std::nullopt;
  }
  return t;
}

}  // namespace jump
