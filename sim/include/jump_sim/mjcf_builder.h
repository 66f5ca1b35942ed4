#pragma once
// Builds the MJCF text of the multibody Mini Cheetah (and a task's scene) from the same jump::RobotModel
// the planner and controller use, so the three cannot drift apart.
//
// Kinematic tree (body frame B at the centre of the four ab/ad joints, x forward, y left, z up):
//   trunk (free joint) -> <LEG>_abad (hinge +x at hipOffset(leg)) -> <LEG>_thigh (hinge "0 -1 0" at the
//   end of the ab/ad link, (0, s L0, 0)) -> <LEG>_shank (hinge "0 -1 0" at (0, 0, -L1)) -> foot sphere at
//   (0, 0, -L2). This is Cheetah-Software's convention used by jump::LegKinematics: positive hip swings
//   the foot forward, the stand (0, -0.8, 1.6) puts the knee behind the hip.
// Masses: trunk + per-leg ab/ad link, thigh, shank from the robot YAML (sum = `mass`), with the mass model
// of jump::compositeInertia (ab/ad link = point mass at the hip pitch joint, thigh and shank = uniform
// rods, trunk centred at B with jump::trunkInertia), so the whole robot's inertia at the stand has the
// diagonal of paper Table I (body_inertia) and matches compositeInertia(model, q) in every posture, except
// for TrunkInertial::inertia_adjustment (below).
// Actuators: one motor per joint, +-tau_max; armature = rotor_inertia * gear_ratio^2; damping from YAML.
#include <string>

#include "jump/jump_task.h"
#include "jump/robot_model.h"
#include "jump_sim/sim_config.h"

namespace jump::sim {

// Names used in the MJCF (tests and tools look bodies and geoms up by them).
std::string jointName(int leg, int joint);   // "FR_abad", "FR_hip", "FR_knee"
std::string footGeomName(int leg);           // "FR_foot"
constexpr const char* kTrunkBody = "trunk";
constexpr const char* kGroundGeom = "ground";

// Trunk inertial properties (from common/composite_inertia.h) and what they give the whole robot.
struct TrunkInertial {
  Vec3 com_B = Vec3::Zero();         // m, trunk CoM in B (zero: centred)
  Vec3 inertia_diag = Vec3::Zero();  // kg m^2, about the trunk CoM, axes of B
  // kg m^2 added to jump::trunkInertia so that the trunk is a physical rigid body (triangle inequality of
  // principal inertias). With the shipped YAML: +0.0183 on z (whole-robot Izz 0.260 instead of 0.242),
  // roll and pitch exact.
  Vec3 inertia_adjustment = Vec3::Zero();
  Mat3 whole_robot_inertia = Mat3::Zero();  // kg m^2, about the whole CoM at the stand
  Vec3 whole_robot_com_B = Vec3::Zero();    // m, whole CoM at the stand, B
};
// Throws jump::ConfigError when the leg masses alone exceed the Table I inertia on some axis.
TrunkInertial trunkInertial(const RobotModel& robot);

// The MJCF document. `task` (may be null) adds its obstacles, windows and desk to the scene.
std::string buildMjcf(const RobotModel& robot, const SimConfig& config, const JumpTask* task = nullptr);

}  // namespace jump::sim
