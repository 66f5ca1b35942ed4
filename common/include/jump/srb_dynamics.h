#pragma once
// Single-rigid-body centroidal dynamics, paper Eq. (5)-(6), in 3-D and in the planar reduction used by the
// planner. Inertia is constant in the body frame.
#include <vector>

#include "jump/types.h"

namespace jump {

// 3-D body state. World frame W: z up, gravity -z.
struct RigidBodyState {
  Vec3 pos_W = Vec3::Zero();      // CoM position
  Mat3 R_WB = Mat3::Identity();   // body orientation (body -> world)
  Vec3 vel_W = Vec3::Zero();      // CoM velocity
  Vec3 omega_W = Vec3::Zero();    // angular velocity
};

// A contact force applied at a point.
struct PointForce {
  Vec3 point_W;  // application point (foot), world frame
  Vec3 force_W;  // force on the robot, world frame
};

struct SrbParams {
  double mass = 0;       // kg
  Mat3 inertia_B;        // kg m^2, body frame
  double gravity = 9.81; // m/s^2
};

// m r'' = sum f - m g ;  d(I_W w)/dt = sum (p_i - r) x f_i  with I_W = R I_B R^T.
void srbAccelerations(const SrbParams& p, const RigidBodyState& s, const std::vector<PointForce>& forces,
                      Vec3* acc_W, Vec3* alpha_W);
// One RK4 step of length dt with forces held constant over the step (points move with the body is NOT
// modelled: stance feet are fixed in W, which is what contact means).
RigidBodyState srbStepRk4(const SrbParams& p, const RigidBodyState& s, const std::vector<PointForce>& forces,
                          double dt);
// Classic RK4 with forces that vary over the step: f_start at the step's start, f_mid at its middle (stages
// 2 and 3), f_end at its end (e.g. planned GRFs sampled at t, t + dt/2, t + dt).
RigidBodyState srbStepRk4(const SrbParams& p, const RigidBodyState& s, const std::vector<PointForce>& f_start,
                          const std::vector<PointForce>& f_mid, const std::vector<PointForce>& f_end, double dt);
// Angular momentum about the CoM, world frame.
Vec3 srbAngularMomentum(const SrbParams& p, const RigidBodyState& s);

// Planar reduction (paper Fig. 2). Plane axes (u, z) with u = x (sagittal) or y (frontal); theta is the
// rotation about the plane's normal axis, positive by the right-hand rule about +y (sagittal: pitch) or +x
// (frontal: roll).
enum class Plane { kSagittal, kFrontal };

struct PlanarState {
  double u = 0, z = 0, theta = 0;     // m, m, rad
  double du = 0, dz = 0, dtheta = 0;  // m/s, m/s, rad/s
};

struct PlanarForce {
  Vec2 point;  // (u, z) application point, world
  Vec2 force;  // (f_u, f_z) on the robot, world
};

struct PlanarSrbParams {
  double mass = 0;     // kg
  double inertia = 0;  // kg m^2 about the plane normal (Iyy sagittal, Ixx frontal)
  double gravity = 9.81;
  Plane plane = Plane::kSagittal;
};

// Moment about the plane normal of force f at lever arm r = point - CoM: sagittal (r x f)_y = r_z f_x -
// r_x f_z, frontal (r x f)_x = r_y f_z - r_z f_y.
double planarMoment(Plane plane, const Vec2& lever, const Vec2& force);
// (u'', z'', theta'') for the given forces.
Eigen::Vector3d planarAccelerations(const PlanarSrbParams& p, const PlanarState& s,
                                    const std::vector<PlanarForce>& forces);
PlanarState planarStepRk4(const PlanarSrbParams& p, const PlanarState& s, const std::vector<PlanarForce>& forces,
                          double dt);

}  // namespace jump
