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
    // Roll -2 pi to the left over a 27 cm wall 5 cm thick; its near face 0.30 m left of the CoM (16 cm beyond
    // the left toe); landing 0.60 m to the left puts the right feet ~0.45 m left of the start, 10 cm beyond the
    // wall's far face. Closer walls are out of reach of the left-pair push: in the frontal plane a stance leg's
    // thigh and shank lie on its hip-foot line, which must pass above the wall's margin while the CoM moves left
    // past the pushing foot (near face 0.20: obstacle 10-16 left in every seed and solver; 0.25: 0.6-1.3;
    // 0.30: 5 of 5 seeds feasible; docs/planner.md, "Frontal families").
    t = defaultTask(JumpFamily::kLeftFlip);
    t.distance = 0.60;
    t.addObstacle(Obstacle{Obstacle::Kind::kGround, 0.30, 0.35, 0.27});
  } else if (name == "window_30cm") {
    // Front jump through a window: a 30 cm wall 5 cm thick with a lintel 0.75 m up at the same place,
    // 0.28 m ahead (8 cm beyond the front toe); landing 0.80 m ahead puts the standing rear knees 0.46 m
    // ahead, 13 cm beyond the wall's far face. (At 0.75 m the rear knee of the landing posture passes the far
    // margin only just before touchdown; docs/planner.md, "Why the geometry is what it is".)
    t = defaultTask(JumpFamily::kFrontJump);
    t.distance = 0.80;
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
