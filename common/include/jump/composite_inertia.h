#pragma once
// Whole-robot (composite) inertia for a joint posture, from the multibody mass split in the robot YAML.
// Used where the constant-inertia rigid body is too coarse (flips: tucked legs spin faster, DESIGN.md
// section 12) and to give the simulator's trunk the inertia that makes the stand match paper Table I.
//
// Mass model, per leg: the ab/ad link as a point mass at the hip pitch joint (it carries the hip motor),
// the thigh and the shank as uniform rods between their joints. The trunk is a rigid body centred at the
// body-frame origin B (the geometric centre of the four ab/ad joints).
#include "jump/robot_model.h"

namespace jump {

// Whole-robot centre of mass relative to B, in B, for joint angles q.
Vec3 compositeComOffset(const RobotModel& model, const JointVector& q);
// Whole-robot inertia about the whole-robot CoM, axes of B, for joint angles q (trunk inertia from
// trunkInertia()).
Mat3 compositeInertia(const RobotModel& model, const JointVector& q);
// The trunk's own inertia about its centre (diagonal, B) chosen so that compositeInertia at the stand
// equals model.body_inertia_B (paper Table I). Throws ConfigError if the legs alone exceed it.
Mat3 trunkInertia(const RobotModel& model);

}  // namespace jump
