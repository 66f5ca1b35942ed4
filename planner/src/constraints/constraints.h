#pragma once
// The kino-dynamic constraint groups of paper III-C plus our validity group, each its own small unit with
// one interface: from a rollout to raw violation measures f_ij >= 0 (0 = satisfied), j < kConstraintsPerGroup.
#include <array>
#include <memory>
#include <vector>

#include "formulation/jump_model.h"

namespace jump::planner {

using GroupViolations = std::array<double, kConstraintsPerGroup>;
using AllViolations = std::array<GroupViolations, kNumConstraintGroups>;  // indexed by ConstraintGroup

struct ConstraintContext {
  const TaskSetup& setup;
  const DecodedPlan& plan;
  const std::vector<Sample>& samples;
  // Fraction by which limits are tightened on the optimiser's coarse grid (0 on the final 1 ms grid), so
  // that peaks between coarse samples stay inside the real limits.
  double tighten = 0.0;
};

class Constraint {
 public:
  virtual ~Constraint() = default;
  virtual ConstraintGroup group() const = 0;
  // Adds this group's violations to *v (zeroed by the caller).
  virtual void evaluate(const ConstraintContext& ctx, GroupViolations* v) const = 0;
};

std::unique_ptr<Constraint> makeContactForceConstraint();
std::unique_ptr<Constraint> makeFrictionConeConstraint();
std::unique_ptr<Constraint> makeJointAngleConstraint();
std::unique_ptr<Constraint> makeJointSpeedConstraint();
std::unique_ptr<Constraint> makeJointTorqueConstraint();
std::unique_ptr<Constraint> makeJointHeightConstraint();
std::unique_ptr<Constraint> makeObstacleConstraint();
std::unique_ptr<Constraint> makeValidityConstraint();
std::unique_ptr<Constraint> makeLegClearanceConstraint();
// One of each group, in ConstraintGroup order.
std::vector<std::unique_ptr<Constraint>> makeAllConstraints();
// Evaluates every group.
AllViolations evaluateConstraints(const std::vector<std::unique_ptr<Constraint>>& set, const ConstraintContext& ctx);

// Energy: integral over all 12 joints of |tau qd| dt (trapezoid over the samples), J.
double jointEnergy(const TaskSetup& setup, const std::vector<Sample>& samples);

// Geometry helpers for the obstacle and height checks (constraints/obstacle_geometry.cpp).
double pointDepth(const Rect2& r, const Vec2& p);                  // > 0 inside
double segmentDepth(const Rect2& r, const Vec2& a, const Vec2& b);  // > 0 if the segment enters r
// Overlap depth of a rotated box (centre, half extents along its axes ea, ez) with r (SAT), > 0 overlapping.
double boxDepth(const Rect2& r, const Vec2& centre, const Vec2& ea, const Vec2& ez, double half_a, double half_z);

// Distance between segments p1-q1 and p2-q2, either possibly a point (constraint_leg_clearance.cpp; V = Vec2, Vec3).
template <class V>
double segmentDistance(const V& p1, const V& q1, const V& p2, const V& q2);

}  // namespace jump::planner
