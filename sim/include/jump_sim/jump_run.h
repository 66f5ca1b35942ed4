#pragma once
// One closed-loop jump in MuJoCo: stand, jump, land, stand, with a controller behind the RobotBridge seam,
// and the metrics that judge it (sim_jump, certification, tests). The events come from the physics
// (jump_events.h), the decision from the judge (jump_judge.h).
//
// Success: lands within position_tolerance (10 cm, horizontal, of B = the trunk frame origin vs
// JumpTask::targetPosition) and orientation_tolerance (10 deg, geodesic angle to the target attitude, the
// rotation about the family's axis counted continuously so a missing flip is not "identity = upright"),
// no robot geom but the feet touches ground, obstacle or desk at any time, and the robot stands after
// (controller landed and not faulted, four feet down, level, at the stand height, at rest).
#include <array>
#include <string>
#include <vector>

#include "jump/jump_task.h"
#include "jump/trajectory.h"
#include "jump_sim/loop_controller.h"
#include "jump_sim/mujoco_plant.h"

namespace jump::sim {

struct RunOptions {
  double stand_time = 0.8;        // s of standing before the jump is requested
  double max_ready_wait = 4.0;    // s more to wait for the controller to be ready
  double max_jump_time = 5.0;     // s after the request for the controller to report landed
  double settle_time = 1.0;       // s of standing after landed before the final measurement
  double position_tolerance = 0.10;              // m
  double orientation_tolerance = 10.0 * M_PI / 180.0;  // rad
  // The tightened bar (success_tight): a success that also lands within these.
  double tight_position_tolerance = 0.05;               // m
  double tight_orientation_tolerance = 5.0 * M_PI / 180.0;  // rad
  double record_rate_hz = 0;      // > 0: keep a RunLog sample at this rate
  const Trajectory* plan = nullptr;  // for take-off / touchdown diagnostics against the plan (optional)
};

struct RunSample {
  double t = 0;                   // s, back-end time
  Vec3 pos_W = Vec3::Zero();      // B
  Quat quat = Quat::Identity();
  double rotation = 0;            // rad, continuous rotation about the family's axis
  JointVector q{}, qd{}, tau{}, q_des{};
  std::array<bool, kNumLegs> contact{};
  std::array<Vec3, kNumLegs> foot_force_W{};  // N, ground on foot, world
  std::array<Vec3, kNumLegs> foot_pos_W{};    // m, foot sphere centres, world
  Vec3 com_W = Vec3::Zero();      // m, whole-robot CoM, world
  int stage = 0;                  // LoopStage
};

struct RunLog {
  std::vector<RunSample> samples;
  double plan_start_time = -1;    // back-end time of the first planned frame
};

struct JumpMetrics {
  bool success = false;
  bool success_tight = false;     // success, and within the tightened bar (5 cm, 5 deg)
  double landing_position_error_m = 0;
  double landing_orientation_error_rad = 0;
  // Onsets, latched at every physics step, of a non-foot robot geom touching the world, a self contact, or a foot
  // touching an obstacle.
  int non_foot_contacts = 0;
  std::vector<std::string> non_foot_contact_geoms;  // "RR_shank/ground", ...
  bool stood_after = false;
  double peak_torque_nm = 0;      // max |applied joint torque|
  double realtime_factor = 0;     // simulated / wall-clock seconds, controller included
  bool jumped = false;            // all feet left the ground after the request
  std::string controller;
  std::string failure;            // why not success ("" on success)
  std::string fault;              // controller fault, if any
  double sim_time = 0, wall_time = 0;  // s
  // Measured events, seconds since the first planned frame (< 0: not seen).
  double takeoff_time = -1, touchdown_time = -1;
  double planned_takeoff_time = -1, planned_touchdown_time = -1;
  Vec3 takeoff_com_vel_W = Vec3::Zero(), planned_takeoff_vel_W = Vec3::Zero();
  double takeoff_rate = 0, planned_takeoff_rate = 0;   // rad/s about the family's axis
  double takeoff_angular_momentum = 0;                 // kg m^2/s about the family's axis (whole robot)
  double touchdown_rotation = 0, planned_touchdown_rotation = 0;  // rad about the axis
  Vec3 touchdown_com_vel_W = Vec3::Zero();
  Vec3 takeoff_body_vel_W = Vec3::Zero();               // B's velocity at take-off (the plan's body_vel_W)
  Vec3 takeoff_pos_W = Vec3::Zero(), planned_takeoff_pos_W = Vec3::Zero();      // B
  Vec3 touchdown_pos_W = Vec3::Zero(), planned_touchdown_pos_W = Vec3::Zero();  // B; final - touchdown = drift
  double flight_max_rate = 0;                           // rad/s
  double rotation = 0;            // rad, total continuous rotation about the axis
  Vec3 final_pos_W = Vec3::Zero(), target_pos_W = Vec3::Zero();
  double max_stance_slip_m = 0;   // m, largest sliding distance of a foot during the push (rolling excluded)
};

// Runs the whole sequence on `plant` (reset to the stand first) with `controller` through a MuJoCo
// RobotBridge. `log` (may be null) receives samples when options.record_rate_hz > 0.
JumpMetrics runClosedLoop(MujocoPlant& plant, LoopController& controller, const JumpTask& task,
                          const RunOptions& options, RunLog* log = nullptr);

// JSON object with every metric (one line).
std::string metricsJson(const JumpMetrics& m);

}  // namespace jump::sim
