#pragma once
// The planner's leg kinematics are common's (jump/leg_kinematics.h): LegKinematics::compute gives every
// point, the Jacobian and the point velocities from one set of sines and cosines; the IK overload with
// LegPoints returns them at the solution from the IK's own sines and cosines.
#include "jump/leg_kinematics.h"

namespace jump::planner {

using jump::LegPoints;
using LegGeometry = jump::LegKinematics;

}  // namespace jump::planner
