#pragma once
// The planar oblique-symmetric SRB jump model (paper II, III-B; docs/formulation.md): the task's constants
// (TaskSetup), a design vector decoded into phase-wise polynomial motions and GRFs (DecodedPlan), and the
// rollout that turns a plan into samples of body motion, foot forces, joint angles, speeds and torques.
#include <array>
#include <cmath>
#include <vector>

#include "jump/composite_inertia.h"
#include "jump/jump_task.h"
#include "jump/srb_dynamics.h"
#include "jump/trajectory.h"
#include "jump_planner/planner_config.h"
#include "formulation/design_layout.h"
#include "formulation/leg_geometry.h"
#include "formulation/polynomial.h"

namespace jump::planner {

enum class ModelKind { kSagittal, kFrontal, kYaw };

// An axis-aligned rectangle in the family's plane (u along the axis, z up), world frame.
struct Rect2 {
  double u_lo, u_hi, z_lo, z_hi;  // +-infinity allowed
};

// One leg's terms of the composite sums about the normal axis (compositeAboutNormal), link by link: inertia,
// internal momentum, mass times the link CoM and its velocity (from B, in B), and mass. The composite adds them
// in a fixed order, so terms computed once for a posture give bit-identical sums.
// No member initialisers: scratch arrays of them cost nothing to declare; `{}` zeroes one.
struct LegInertiaTerms {
  std::array<double, kJointsPerLeg> I, h, mass;
  std::array<Vec3, kJointsPerLeg> mp, mv;
};

// The flight postures at rest, computed once per decode (speed: most flight samples hold a posture):
// the counted legs' points with zero joint speed in their swings' tuck and in the landing posture, and the
// composite inertia / internal momentum with every counted leg tucked or landed. Used only where a swing
// holds exactly the cached posture, so results are bit-identical to computing them afresh.
struct RestPostures {
  bool has_tucked = false, has_landed = false;
  std::array<Vec3, kNumLegs> q_tucked{}, q_landed{};
  std::array<LegPoints, kNumLegs> tucked{}, landed{};
  std::array<LegInertiaTerms, kNumLegs> tucked_terms{}, landed_terms{};  // at zero joint speed
  double I_tucked = 0, h_tucked = 0, I_landed = 0, h_landed = 0;
  Vec3 com_tucked = Vec3::Zero(), com_landed = Vec3::Zero();  // composite CoM from B, B (in-plane components)
};

// Everything about the task and the robot that does not depend on the design vector.
struct TaskSetup {
  RobotModel robot;
  const PlannerConfig* config = nullptr;
  LegGeometry geom;
  JumpTask task;
  ModelKind kind = ModelKind::kSagittal;
  double sigma = 1.0;      // mirror sign of the family (canonical orientation)
  double kappa = 1.0;      // moment sign: M = kappa (r_z f_u - r_u f_z); +1 sagittal, -1 frontal
  Vec3 axis_u_W, normal_W; // plane axis (x or y) and rotation axis (y, x, or z for yaw)
  int push_leg = kRL;      // representative physical leg of the pair that pushes last (FR = 0 or RL = 3)
  int lift_leg = kFR;      // the other pair (planar only)
  double mass = 0, inertia = 0, gravity = 9.81;  // inertia: the stand's whole-robot inertia about normal_W
  // Stance inertia about normal_W in phase 1 (four feet) and phase 2 (the pushing pair): the stand's, or for
  // frontal families the effective inertia with those feet planted (config stance.frontal_roll_inertia).
  std::array<double, 2> stance_inertia{};
  // The phase-2 inertia is then calibrated to the flight's angular momentum (phase2_solve.cpp).
  bool calibrate_stance_rotation = false;
  // Sagittal flips (config stance.sagittal_pitch_inertia: multibody): phase 2 turns the trunk as the multibody
  // robot does under the planned joint motion (momentum about the whole-robot CoM, phase2_solve.cpp).
  bool multibody_stance2 = false;
  double stand_z = 0;                            // CoM height standing
  std::array<Vec3, kNumLegs> foot_W{};           // stance foot points (shank tip), world
  // Every leg's points in the stand posture at zero joint speed, B: where an out-of-reach stance leg is put.
  std::array<LegPoints, kNumLegs> stand_points{};
  // Share of its pair's force each physical leg carries: 1/2 in the sagittal plane (pairs symmetric about
  // the CoM); frontal pairs (front + rear leg of a side) split so that they exert no pitch moment.
  std::array<double, kNumLegs> pair_share{};
  std::array<bool, kNumLegs> lifts_at_T1{};      // legs of the pair that lifts first (planar)
  // Target touchdown pose (u along the axis, CoM height, rotation about normal_W).
  double u3 = 0, z3 = 0, theta3 = 0;
  double foot_lead = 0;  // m, mean foot lead of the landing posture along the axis (touchdown aimed short by it)
  std::array<Vec3, kNumLegs> q_land{}, q_tuck{};  // landing and full-tuck postures per physical leg
  // Obstacles in the plane (enlarged by the margin) and the raised landing surface.
  std::vector<Rect2> obstacles_nonfoot, obstacles_foot;
  bool has_desk = false;
  double desk_height = 0, desk_start = 0, desk_dir = 1;  // surface at z = height for dir*(u - start) >= 0
  LegMassModel mass_model;  // the legs' links (jump/composite_inertia.h)
  // Sagittal obstacle task with the obstacle-swing design extension (config obstacle_swing): the layout adds
  // the rear pair's tuck depth, the full-tuck hip of the front and rear pair and the untuck lead of each pair.
  bool obstacle_swing = false;
  // Optimiser's stance grid for this task (s): sampling.stance_dt, or frontal_obstacle.stance_dt for a frontal
  // task with obstacles.
  double stance_dt = 0.01;
  // Jump over obstacles (config obstacle_swing.over; ground or aerial obstacles, no desk): the full-tuck hip
  // angles are used as they are (the tuck depths fold only the knees) and the untuck ramps over its whole lead.
  bool over_obstacle = false;
  // Front jump whose ground obstacle lies between the rear and front stand feet at the target (config
  // obstacle_swing.straddle): it lands with the front pair beyond the obstacle and the rear pair short of it, in
  // the straddle landing posture (docs/planner.md, "Straddled ground obstacles").
  bool straddle_obstacle = false;
  DesignLayout layout;  // set by the constructor: 10 yaw, 18 planar, 23 planar with the obstacle swing
  std::vector<double> lower, upper;  // design bounds by layout index (physical signs applied at decode)
  // The landing posture at rest (its part of RestPostures), computed once at construction from q_land.
  RestPostures landed_rest;

  TaskSetup(const RobotModel& robot, const PlannerConfig& config, const JumpTask& task);
  bool planar() const { return kind != ModelKind::kYaw; }
  // Physical legs whose joints are checked (the representative ones for planar families).
  int numCheckedLegs() const { return planar() ? 2 : 4; }
  int checkedLeg(int i) const { return planar() ? (i == 0 ? kFR : kRL) : i; }
  double surfaceHeight(double u) const {
    return (has_desk && desk_dir * (u - desk_start) >= 0.0) ? desk_height : 0.0;
  }
  // World (u, z) of a body-frame point for body pose (u, z, theta).
  Vec2 toPlane(const Vec3& p_B, double u, double z, double theta) const;
  // Velocity in the plane of a body-frame offset p_B moving at p_B' (B) while the body turns at `rate`.
  Vec2 planeVelocity(const Vec3& p_B, const Vec3& p_vel_B, double theta, double rate) const;
  Vec2 planeVelocity(const Vec3& p_B, const Vec3& p_vel_B, double c, double s, double rate) const;
  // Same with cos/sin of theta precomputed.
  Vec2 toPlane(const Vec3& p_B, double u, double z, double c, double s) const;
  Mat3 rotation(double theta) const;
  Mat3 rotation(double c, double s) const;
};

// Inline: the constraints call these per point and sample.
inline Mat3 TaskSetup::rotation(double c, double s) const {
  Mat3 R;
  if (kind == ModelKind::kSagittal) R << c, 0, s, 0, 1, 0, -s, 0, c;
  else if (kind == ModelKind::kFrontal) R << 1, 0, 0, 0, c, -s, 0, s, c;
  else R << c, -s, 0, s, c, 0, 0, 0, 1;
  return R;
}
inline Mat3 TaskSetup::rotation(double theta) const { return rotation(std::cos(theta), std::sin(theta)); }

inline Vec2 TaskSetup::toPlane(const Vec3& p_B, double u, double z, double c, double s) const {
  // Components of p_B along the plane axis (a) and z, rotated about the normal.
  if (kind == ModelKind::kSagittal) {
    // R_y(theta): x' = c x + s z, z' = -s x + c z
    return Vec2(u + c * p_B.x() + s * p_B.z(), z - s * p_B.x() + c * p_B.z());
  }
  if (kind == ModelKind::kFrontal) {
    // R_x(theta): y' = c y - s z, z' = s y + c z
    return Vec2(u + c * p_B.y() - s * p_B.z(), z + s * p_B.y() + c * p_B.z());
  }
  return Vec2(0.0, z + p_B.z());  // yaw: heights only
}
inline Vec2 TaskSetup::toPlane(const Vec3& p_B, double u, double z, double theta) const {
  return toPlane(p_B, u, z, std::cos(theta), std::sin(theta));
}
inline Vec2 TaskSetup::planeVelocity(const Vec3& p_B, const Vec3& p_vel_B, double c, double s, double rate) const {
  // d/dt toPlane(p, 0, 0, theta) = toPlane(p', ...) + rate * d/dtheta toPlane(p, ...), the latter the offset
  // turned a quarter: sagittal (a, b) -> (b, -a), frontal (a, b) -> (-b, a); yaw: heights do not turn.
  const Vec2 w = toPlane(p_B, 0.0, 0.0, c, s), v = toPlane(p_vel_B, 0.0, 0.0, c, s);
  if (kind == ModelKind::kSagittal) return v + rate * Vec2(w.y(), -w.x());
  if (kind == ModelKind::kFrontal) return v + rate * Vec2(-w.y(), w.x());
  return v;
}
inline Vec2 TaskSetup::planeVelocity(const Vec3& p_B, const Vec3& p_vel_B, double theta, double rate) const {
  return planeVelocity(p_B, p_vel_B, std::cos(theta), std::sin(theta), rate);
}

// Segment of a swing at a time: moving, or at rest in the tuck or the landing posture.
enum class SwingSegment { kMoving, kTucked, kLanded };

// Joint-space flight swing of one physical leg: Hermite from the lift-off state into the tuck, hold,
// smooth untuck into the landing posture, hold (docs/formulation.md, "flight").
struct Swing {
  double t0 = 0, t_tucked = 0, t_untuck = 0, t_landed = 0;
  // > 0 and < t_tucked: the knee reaches its tuck angle by then (knee first; ab/ad and hip by t_tucked).
  double t_knee_tucked = 0;
  Vec3 q0 = Vec3::Zero(), qd0 = Vec3::Zero(), q_tuck = Vec3::Zero(), q_land = Vec3::Zero();
  SwingSegment eval(double t, Vec3* q, Vec3* qd) const;
};

// A decoded design: phase times, polynomial motions, GRFs, flight swing and rotation.
struct DecodedPlan {
  bool ok = false;             // false: the design could not be decoded (see residual)
  double residual = 0;         // boundary-state mismatch / solver failure measure (validity group)
  double T1 = 0, T2 = 0, T3 = 0, d1 = 0, d2 = 0, d3 = 0;
  double tuck_depth = 0;       // of the front / right pair (and every leg without the obstacle swing)
  PlanarState s1, s2, s3;      // B's states at T1, T2, T3 (u along the axis; yaw: u = 0, theta = yaw)
  // The whole-robot CoM at take-off, in the plane (u, z), and its velocity: ballistic in flight. B, the trunk,
  // follows it offset by the legs' composite CoM (their mass is half the robot's).
  Vec2 com2 = Vec2::Zero(), com_vel2 = Vec2::Zero();
  AxisMotion p1u, p1z, p1th;   // phase 1, tau = t
  AxisMotion p2u, p2z, p2th;   // phase 2, tau = t - T1
  double flight_L = 0;         // angular momentum in flight about the normal axis (composite model)
  double stance_inertia2 = 0;  // phase-2 stance inertia about the normal axis used (TaskSetup::stance_inertia)
  // Multibody phase 2 (TaskSetup::multibody_stance2): the whole-robot CoM's offset from B in the plane
  // (u, z), tau = t - T1; the trunk turns by stance_inertia2 theta'' = M_c, M_c the GRF moment about that CoM.
  bool p2_multibody = false;
  Poly p2_ou, p2_oz;
  std::array<Swing, kNumLegs> swing{};
  std::array<bool, kNumLegs> swing_valid{};
  RestPostures rest;
};

// One rollout sample.
struct Sample {
  double t = 0;
  JumpPhase phase = JumpPhase::kFourFeet;
  PlanarState body;                          // u, z, theta and rates
  double cth = 1, sth = 0;                   // cos, sin of body.theta
  std::array<uint8_t, kNumLegs> contact{};
  std::array<Vec3, kNumLegs> force_W{};      // GRF on each physical foot, world
  std::array<Vec3, kNumLegs> q{}, qd{}, tau{};
  // Body frame. Planar models compute the points of TaskSetup::checkedLeg's legs (FR, RL) only: the partner legs'
  // q, qd, tau are mirrored copies, their points keep whatever an earlier sample left there (nothing reads them;
  // computing them would cost every evaluation).
  std::array<LegPoints, kNumLegs> pts{};
  double reach_excess = 0;                   // > 0: a stance foot out of reach (m)
  Vec3 com_B = Vec3::Zero(), com_vel_B = Vec3::Zero();  // flight: composite CoM from B and its rate (B)
  double min_leg_drop = 1.0;                 // m, shortest stance leg below its hip (ab/ad singularity at 0)
  double force_rate = 0;                     // N/s, largest |dF/dt| of a pushing pair (planar)
};

// Decode x (design vector, canonical orientation) into a plan. Never throws. `flight_intervals`: Simpson
// intervals of the flight rotation integral (0 = the config's).
void decodeDesign(const TaskSetup& setup, const double* x, DecodedPlan* plan, int flight_intervals = 0);
// Sample times: the phases split into intervals of at most stance_dt / flight_dt, boundaries included.
std::vector<double> sampleTimes(const DecodedPlan& plan, double stance_dt, double flight_dt);
// Same into *out (reuses its storage: no allocation in steady state).
void sampleTimes(const DecodedPlan& plan, double stance_dt, double flight_dt, std::vector<double>* out);
// Roll the plan out at the given sorted times (within [0, T3]).
void rollout(const TaskSetup& setup, const DecodedPlan& plan, const std::vector<double>& times,
             std::vector<Sample>* out);
// Joint angles and speeds of a stance leg whose foot stays at setup.foot_W[leg] while the body moves as
// `body`; false (and *excess > 0) when the foot is out of reach.
bool stanceLeg(const TaskSetup& setup, const PlanarState& body, int leg, Vec3* q, Vec3* qd, LegPoints* pts,
               double* excess);
// Same with R = setup.rotation(body.theta) given (a caller that also needs cos, sin of body.theta).
bool stanceLeg(const TaskSetup& setup, const PlanarState& body, const Mat3& R, int leg, Vec3* q, Vec3* qd,
               LegPoints* pts, double* excess);
// Body position and angular velocity in W for a planar state.
Vec3 bodyPosition(const TaskSetup& setup, const PlanarState& body);
// Effective inertia about the normal axis of the robot at the stand turning with its `planted` feet fixed in W
// (other legs rigid with the trunk): composite inertia plus the planted legs' counter-rotation momentum per
// unit trunk rate.
double plantedInertia(const TaskSetup& setup, const std::array<bool, kNumLegs>& planted);
// Composite (whole-robot) inertia about the normal axis and the legs' internal angular momentum about
// the composite CoM, for joint angles/speeds of all four legs.
// `com_B` (optional): the composite CoM relative to B, in B, its in-plane components (the normal one is 0).
// `known`: per leg, points already computed for (q, qd) (nullptr: compute them); `known_terms`: per leg with
// known points, its terms for (q, qd) (nullptr: compute them).
void compositeAboutNormal(const TaskSetup& setup, const std::array<Vec3, kNumLegs>& q,
                          const std::array<Vec3, kNumLegs>& qd, double* inertia, double* internal_momentum,
                          std::array<LegPoints, kNumLegs>* points = nullptr,
                          const std::array<const LegPoints*, kNumLegs>* known = nullptr, Vec3* com_B = nullptr,
                          Vec3* com_vel_B = nullptr,
                          const std::array<const LegInertiaTerms*, kNumLegs>* known_terms = nullptr);
// One leg's terms for its points p at joint speeds qd (the points' velocities must be those of qd).
void legInertiaTerms(const TaskSetup& setup, int leg, const LegPoints& p, const Vec3& qd, LegInertiaTerms* out);
// The composite inertia and internal momentum about the composite CoM from the counted legs' terms (planar: FR
// and RL; the others unread), as compositeAboutNormal.
void compositeFromTerms(const TaskSetup& setup, const std::array<const LegInertiaTerms*, kNumLegs>& terms,
                        double* inertia, double* internal_momentum, Vec3* com_B = nullptr, Vec3* com_vel_B = nullptr);
// Fill plan->rest: the landing posture (setup.landed_rest, computed by landedRest from setup.q_land), the tuck from
// the counted legs' swings (all made).
RestPostures landedRest(const TaskSetup& setup);
void computeLandedRest(const TaskSetup& setup, DecodedPlan* plan);
void computeTuckedRest(const TaskSetup& setup, DecodedPlan* plan);
// One leg's terms at the times its swing was evaluated, valid while that swing stays as it is (the decoder's
// fixed point re-evaluates the lifting pair, whose swing it does not change, at the same times).
struct SwingTermsMemo {
  static constexpr int kCapacity = 16;
  int leg = -1;  // none
  int size = 0;
  std::array<double, kCapacity> t{};
  std::array<LegInertiaTerms, kCapacity> terms{};
  const LegInertiaTerms* find(double time) const {
    for (int i = 0; i < size; ++i)
      if (t[i] == time) return &terms[i];
    return nullptr;
  }
};
// Swing states of the legs that count in flight (planar: FR and RL; the others are left untouched) at time
// t of the flight and the composite inertia / internal momentum there, using plan.rest where legs hold a
// posture. `points` (optional) receives the counted legs' points; without it, `memo` (optional) supplies and
// keeps its leg's terms.
void flightComposite(const TaskSetup& setup, const DecodedPlan& plan, double t, std::array<Vec3, kNumLegs>* q,
                     std::array<Vec3, kNumLegs>* qd, double* inertia, double* internal_momentum,
                     std::array<LegPoints, kNumLegs>* points = nullptr, Vec3* com_B = nullptr,
                     Vec3* com_vel_B = nullptr, SwingTermsMemo* memo = nullptr);
// Trunk rotation rate (L - h) / I in flight at time t for the plan's leg swings and angular momentum L; the
// composite CoM from B and its rate there (optional).
double flightRate(const TaskSetup& setup, const DecodedPlan& plan, double L, double t, SwingTermsMemo* memo = nullptr,
                  Vec3* com_B = nullptr, Vec3* com_vel_B = nullptr);

}  // namespace jump::planner
