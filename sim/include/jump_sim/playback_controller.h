#pragma once
// The sim's own minimal controller (not the project's FSM, see loop_controller.h): stand by joint PD,
// blend into the first frame, play the planned push with PD + feed-forward (paper Eq. 14-15), follow the
// plan's flight joints (or a tuck for flips), switch to landing gains on the first detected foot contact and
// low-pass into the stand (Eq. 16). Touchdown comes from the joint torques (estimated vertical foot force),
// as on hardware. Used by the sim's tests and as a baseline for diagnosing plans.
#include <memory>

#include "jump/robot_model.h"
#include "jump/trajectory.h"
#include "jump_sim/loop_controller.h"

namespace jump::sim {

struct PlaybackConfig {
  double dt = 0.001;  // s
  Vec3 stand_kp = Vec3(100, 100, 100), stand_kd = Vec3(2, 2, 2);
  Vec3 stance_kp = Vec3(100, 100, 100), stance_kd = Vec3(2.5, 2.5, 2.5);
  Vec3 flight_kp = Vec3(60, 60, 60), flight_kd = Vec3(1.5, 1.5, 1.5);
  Vec3 landing_kp = Vec3(75, 135, 135), landing_kd = Vec3(4.5, 7.5, 7.5);  // 3 x paper IV-C
  double blend_duration = 0.3;         // s
  double ready_time = 0.5;             // s of quiet standing before a jump is accepted
  double landing_time_constant = 0.05; // s, Eq. 16 filter
  double landing_blend_duration = 0.4; // s, landing posture -> stand
  double touchdown_force = 25.0;       // N, estimated vertical foot force
  double min_flight_time = 0.05;       // s after take-off
  double touchdown_arm_lead = 0.08;    // s before the planned touchdown the detector is armed
  bool tuck_for_flips = true;          // flips: tuck instead of the plan's flight joints
  double tuck_ramp = 0.08;             // s
  Vec3 tuck_front_q = Vec3(0, -1.2, 2.6), tuck_rear_q = Vec3(0, 0.4, 2.6);
  double untuck_lead = 0.15;           // s before the planned touchdown
  Vec3 landing_front_q = Vec3(0, -0.5, 1.2), landing_rear_q = Vec3(0, -1.0, 1.2);
};

// `trajectory` is the plan the next requestJump plays (must outlive the controller).
std::unique_ptr<LoopController> makePlaybackController(const RobotModel& robot, const PlaybackConfig& config,
                                                       const Trajectory* trajectory);

}  // namespace jump::sim
