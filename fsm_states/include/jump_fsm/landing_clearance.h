#pragma once
// Where the landing may shift each foot: the capture shift (landingPosture) moves every foot along the
// touchdown velocity, and a foot planned next to a ground obstacle would be moved onto it. The plan's touchdown
// feet were checked clear of the task's obstacles; these bounds keep each shifted foot on its side of them.
#include <array>
#include <limits>

#include "jump/jump_task.h"
#include "jump/types.h"

namespace jump::fsm {

// Per foot, the range of its shift along axis_W (the family's axis, plan frame W) that keeps the foot sphere
// `clearance` clear of every ground obstacle it was planned beside. Unbounded: +-infinity.
struct LandingShiftBounds {
  Vec3 axis_W = Vec3::UnitX();
  std::array<double, kNumLegs> min, max;
  LandingShiftBounds() {
    min.fill(-std::numeric_limits<double>::infinity());
    max.fill(std::numeric_limits<double>::infinity());
  }
};

// planned_feet_W: foot centres at the planned touchdown (W). clearance: from the foot centre to the obstacle's
// face (the foot radius plus a margin), m.
LandingShiftBounds landingShiftBounds(const JumpTask& task, const std::array<Vec3, kNumLegs>& planned_feet_W,
                                      double clearance);

// shift_W moved along bounds.axis_W into leg's range.
Vec3 boundedShift(const LandingShiftBounds& bounds, int leg, const Vec3& shift_W);

}  // namespace jump::fsm
