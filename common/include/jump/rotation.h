#pragma once
// Roll, pitch, yaw (ZYX) <-> rotation matrix, the one convention of the whole project (trajectory frames'
// body_rpy, the state estimate's rpy, the task's target attitude): R = Rz(yaw) Ry(pitch) Rx(roll), body -> world.
#include "jump/types.h"

namespace jump {

// Body -> world rotation of the attitude rpy = (roll, pitch, yaw), rad. Any angles (continuous rpy such as a
// pitch of -2 pi give the same rotation as 0).
Mat3 rotationFromRpy(const Vec3& rpy);
// (roll, pitch, yaw) of a body -> world rotation: roll, yaw in (-pi, pi], pitch in [-pi/2, pi/2].
Vec3 rpyFromRotation(const Mat3& R_W_B);

}  // namespace jump
