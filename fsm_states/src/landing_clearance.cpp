#include "jump_fsm/landing_clearance.h"

#include <algorithm>

namespace jump::fsm {

LandingShiftBounds landingShiftBounds(const JumpTask& task, const std::array<Vec3, kNumLegs>& planned_feet_W,
                                      double clearance) {
  LandingShiftBounds b;
  b.axis_W = isFrontal(task.family) ? Vec3::UnitY() : Vec3::UnitX();
  if (task.family == JumpFamily::kYawSpin) return b;
  const int n = std::min(std::max(task.num_obstacles, 0), kMaxObstacles);
  for (int leg = 0; leg < kNumLegs; ++leg) {
    const double a = planned_feet_W[leg].dot(b.axis_W);
    for (int i = 0; i < n; ++i) {
      const Obstacle& o = task.obstacles[i];
      if (o.kind != Obstacle::Kind::kGround) continue;
      // A foot planned before the obstacle may move up to its near face, one beyond it back to its far face.
      if (a <= o.start - clearance) b.max[leg] = std::min(b.max[leg], o.start - clearance - a);
      else if (a >= o.end + clearance) b.min[leg] = std::max(b.min[leg], o.end + clearance - a);
    }
  }
  return b;
}

Vec3 boundedShift(const LandingShiftBounds& bounds, int leg, const Vec3& shift_W) {
  const double along = shift_W.dot(bounds.axis_W);
  const double kept = std::min(bounds.max[leg], std::max(bounds.min[leg], along));
  return shift_W + (kept - along) * bounds.axis_W;
}

}  // namespace jump::fsm
