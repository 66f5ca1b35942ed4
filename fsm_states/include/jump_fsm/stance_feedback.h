// Feedback on the trunk during the push, from the sensing the robot has (IMU attitude and rate, leg odometry of
// the planted feet). Joint PD tracking holds the trunk to the plan only while four feet are down: with one pair
// planted (the rear pair of a back flip or a desk jump) the robot pivots about the foot line, and a trunk
// heavier, lighter or off-centre against the plan, or motors a few per cent weak, turn that pivot into a
// take-off velocity error the flight cannot undo (0.1 m/s is 5 cm at touchdown). The correction is a wrench
// on the trunk, dF = m (kp e_p + kv e_v), dM = I (kR e_R + kw e_w) (W, about B), shared among the planted feet
// as the least-squares forces that make it, bounded per foot, added to the feed-forward through each leg's
// Jacobian. Fixed size, no allocation.
#pragma once

#include <array>

#include "jump/leg_types.h"
#include "jump/types.h"

namespace jump::fsm {

struct StanceFeedbackGains {
  double position = 0;        // 1/s^2, kp on B's position error
  double velocity = 0;        // 1/s, kv on B's velocity error
  double attitude = 0;        // 1/s^2, kR on the attitude error
  double rate = 0;            // 1/s, kw on the angular velocity error
  double max_foot_force = 0;  // N, bound on each foot's correction
  bool enabled() const { return position > 0 || velocity > 0 || attitude > 0 || rate > 0; }
};

// Trunk error against the plan (W of the plan): reference minus measured.
struct TrunkError {
  Vec3 position_W = Vec3::Zero();  // m
  Vec3 velocity_W = Vec3::Zero();  // m/s
  Vec3 rotation_W = Vec3::Zero();  // rad, rotation vector taking the measured attitude to the planned one
  Vec3 omega_W = Vec3::Zero();     // rad/s
};

// The wrench (W, about B) the gains ask for: m the robot's mass, I_W its inertia in W.
void stanceWrench(const StanceFeedbackGains& g, const TrunkError& e, double mass, const Mat3& I_W, Vec3* force_W,
                  Vec3* moment_W);

// Ground-on-foot forces (W) of the planted feet whose wrench about B best makes (force_W, moment_W): least
// squares with moments weighted by 1 / lever_m, a small damping for single feet and pairs (a pair on a line
// cannot make a moment about that line), each bounded to max_force. Unplanted feet get zero. Returns the number
// of planted feet.
int distributeWrench(const std::array<bool, kNumLegs>& planted, const std::array<Vec3, kNumLegs>& foot_from_B_W,
                     const Vec3& force_W, const Vec3& moment_W, double max_force,
                     std::array<Vec3, kNumLegs>* forces_W);

}  // namespace jump::fsm
