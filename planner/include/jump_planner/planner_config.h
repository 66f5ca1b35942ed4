#pragma once
// The planner's configuration (config/planner/default.yaml), read once and validated by
// loadPlannerConfig (plan.h). Everything the formulation treats as a margin, a bound or a weight is here.
#include <array>
#include <cmath>
#include <map>
#include <string>
#include <vector>

#include "jump/jump_task.h"
#include "jump_planner/plan.h"

namespace jump::planner {

// Constraint groups (paper III-C plus our validity group). The tier table orders them.
enum class ConstraintGroup : int {
  kContactForce = 0,
  kFrictionCone,
  kJointAngle,
  kJointSpeed,
  kJointTorque,
  kJointHeight,
  kObstacle,
  kValidity,
  kLegClearance,
};
constexpr int kNumConstraintGroups = 9;
// Constraints per group (j of k_ij); max(j) of the paper is the largest of these.
constexpr int kConstraintsPerGroup = 4;
const char* constraintGroupName(ConstraintGroup g);
bool constraintGroupFromName(const std::string& name, ConstraintGroup* out);

using Bound = std::array<double, 2>;  // [lower, upper]

// Design bounds of one family class in canonical orientation (see default.yaml).
struct DesignBounds {
  std::array<Bound, 3> d{};          // phase durations d1, d2, d3
  std::vector<Bound> s1;             // state at T1 (6 planar, 4 yaw)
  std::vector<Bound> touchdown;      // velocities at T3 (3 planar, 2 yaw)
  Bound tuck{0.0, 1.0};              // tuck depth
  Bound shape{0.0, 0.0};             // m/s^2, amplitudes of the GRF shape parameters (planar)
  Bound shape_rotation{0.0, 0.0};    // rad/s^2, amplitude of the phase-1 moment shape (planar)
};

// Which planar leg pushes last in phase 2.
enum class PushPair : int { kLeg0 = 0, kLeg3 = 3, kAll = 4 };

struct FamilyConfig {
  PushPair push_last = PushPair::kLeg3;
  std::string bounds_name;
  // Plain tasks (no obstacle class) landing farther than long_beyond m along the axis use the class
  // long_bounds_name (config families.<family>.long_bounds; empty = none): the two classes overlap about the
  // switch, so no distance either plans falls between them (docs/planner.md, "Long jumps").
  std::string long_bounds_name;
  double long_beyond = 0;
};

struct PlannerConfig {
  std::string source;  // path it was read from

  // fitness
  FitnessMode mode = FitnessMode::kPriority;
  double beta = 1000.0;
  std::array<ConstraintGroup, kNumConstraintGroups> tiers{};  // lowest priority first
  std::array<int, kNumConstraintGroups> tier_of{};           // group -> tier index i
  std::array<double, kNumConstraintGroups> flat_weights{};   // by group

  // margins
  double mu_plan = 0.5, f_zmin = 1.0, f_zmin_fade = 0.015;
  double torque_fraction = 0.8, speed_fraction = 0.9;
  double z_min = 0.05, obstacle_margin = 0.03;
  // Leg-leg clearance (group leg_clearance): gap kept between the legs' collision geoms, thigh and shank capsule
  // radii (the judge's; the foot sphere is the robot's foot_radius), m.
  double leg_clearance = 0.015, thigh_radius = 0.015, shank_radius = 0.010;
  double max_body_speed = 6.0, max_body_rate = 25.0, absurd_joint_speed_factor = 2.5;
  double max_force_rate = 25000.0;

  // sampling
  double stance_dt = 0.004, flight_dt = 0.005, final_dt = 0.001, frame_rate_hz = 200.0;
  int flight_rotation_intervals = 24;
  double coarse_tightening = 0.03;

  // stance: roll inertia of the frontal stance phases. true: the effective inertia with the stance feet planted
  // (docs/formulation.md, "stance rotation"); false: the Table I rigid body's
  bool frontal_effective_stance_inertia = true;
  // stance.sagittal_pitch_inertia.{front_jump, rear_jump, back_flip, front_flip}: the family's phase 2 (one pair
  // planted, the trunk pivots freely about its feet). true (multibody): the trunk turns as the multibody robot under the planned
  // joint motion (effective inertia with the planted pair, GRF moment about the whole-robot CoM;
  // docs/formulation.md "stance rotation"); false (rigid_body): Table I's rigid body about B
  // Indexed by JumpFamily; read for the sagittal families (front/rear jumps and flips), false for the others.
  std::array<bool, kNumFamilies> multibody_stance2{};

  // swing
  double tuck_ramp = 0.09, untuck_lead = 0.15, untuck_ramp = 0.09;
  double landing_hip_forward = 0.25, landing_knee = 1.25, landing_abad_outward = 0.15;
  // Yaw spin touchdown aim (swing.spin_overshoot, docs/planner.md "Yaw spin touchdown"): [touchdown yaw rate
  // rad/s, overshoot rad] knots, rates increasing, overshoot non-decreasing: how far past the planned touchdown
  // yaw the robot ends in MuJoCo with the landing controller, measured. The touchdown yaw is aimed short of the
  // target by the overshoot at the plan's touchdown rate (spinOvershoot). Empty = aim at the target.
  std::vector<std::array<double, 2>> spin_overshoot;
  Vec3 tuck_front = Vec3(0, -1.2, 2.6), tuck_rear = Vec3(0, 0.4, 2.6), tuck_side = Vec3(0, -0.6, 2.6);

  // Obstacle tasks (obstacles or a raised landing surface) of the sagittal families: five more design
  // variables shape each pair's flight swing (docs/formulation.md, "obstacle swing"): the rear pair's own
  // tuck depth, each pair's full-tuck hip angle and each pair's untuck lead.
  bool obstacle_swing = true;
  Bound obstacle_tuck_hip_front{-1.6, -0.4}, obstacle_tuck_hip_rear{-1.4, 1.5};  // rad
  Bound obstacle_untuck_lead{0.06, 0.35};                                        // s before touchdown
  double obstacle_budget_factor = 1.0;  // default budget multiplied by this for obstacle tasks
  double obstacle_landing_hip_forward = 0.45;  // rad, replaces swing.landing_hip_forward for obstacle jumps
  // Obstacle tasks use these bounds classes instead of their family's (family class -> obstacle class).
  std::map<std::string, std::string> obstacle_bounds;
  // Jumps OVER obstacles (ground or aerial obstacles; not a desk): the whole body and all four legs pass the
  // obstacle in flight (config obstacle_swing.over, docs/formulation.md "obstacle swing"). The full-tuck hip
  // angle is used as it is (the tuck depth folds only the knee), the untuck ramps over its whole lead, and
  // these landing posture values and bounds classes replace the obstacle tasks' ones.
  bool over_enabled = false;
  double over_landing_hip_forward = 0.45, over_landing_knee = 1.25;  // rad
  Bound over_untuck_lead{0.06, 0.35};                                   // s before touchdown
  Bound over_tuck_hip_front{-1.6, -0.4}, over_tuck_hip_rear{-1.4, 1.5};  // rad, full-tuck hip bounds
  double over_tuck_hip_ramp_factor = 1.0;  // hip tuck ramp = this x the knee's (knee first when > 1)
  std::map<std::string, std::string> over_bounds;
  // Front jumps whose ground obstacle lies between the rear and front stand feet at the target, no desk, not
  // flips (optional block obstacle_swing.straddle; absent = off): the feet land this much ahead of the stand hip
  // instead of obstacle_landing_hip_forward, so B touches down nearer its stand over the landed feet.
  // MuJoCo: with 0.45 B touched down 15 cm behind it and the front thighs met the obstacle while the body
  // settled forward (docs/planner.md, "Straddled ground obstacles").
  bool straddle_enabled = false;
  double straddle_landing_hip_forward = 0.45;  // rad

  // Obstacle tasks of the frontal families (optional section `frontal_obstacle`; docs/planner.md, "Frontal
  // families"): the optimiser's stance grid (their pushing leg's links and ab/ad torque peak between 10 ms
  // samples: coarse-feasible plans failed the 1 ms check).
  double frontal_obstacle_stance_dt = 0.005;  // s

  std::array<FamilyConfig, kNumFamilies> families{};
  std::map<std::string, DesignBounds> bounds;

  // solver defaults
  std::string default_solver = "lshade";
  long budget = 60000;
  int population = 0;
  long stagnation = 0;

  // Warm-started plans (optional section `warm_start`; docs/library.md "Warm start"): the initial population
  // (0 = the solver's rule), the part of it seeded from the library's designs, the range of their scatter
  // radius (fraction of each bound range) and the budget when none is given (0 = the cold one).
  int warm_count = 8;  // nearest library entries whose designs seed it
  int warm_population = 0;
  double warm_seeded_fraction = 0.5;
  double warm_spread_min = 0.05, warm_spread_max = 0.05;
  long warm_budget = 0;
  long warm_patience = 0;  // evaluations without a feasible design after which the rest of the budget goes cold

  const FamilyConfig& family(JumpFamily f) const { return families[static_cast<int>(f)]; }
  const DesignBounds& boundsFor(JumpFamily f) const { return bounds.at(family(f).bounds_name); }
  // The bounds class of a task landing `distance` m (signed, along the family's axis): for an obstacle task
  // with the obstacle swing the class its family's class maps to, for a plain task landing beyond the family's
  // long_beyond its long class, else the family's class.
  const std::string& boundsName(JumpFamily f, double distance, bool obstacle_task, bool over_task = false) const {
    const FamilyConfig& fc = family(f);
    if (over_task && obstacle_swing && over_enabled) {
      const auto it = over_bounds.find(fc.bounds_name);
      if (it != over_bounds.end()) return it->second;
    }
    if (obstacle_task && obstacle_swing) {
      const auto it = obstacle_bounds.find(fc.bounds_name);
      if (it != obstacle_bounds.end()) return it->second;
    }
    if (!obstacle_task && !fc.long_bounds_name.empty() && std::abs(distance) > fc.long_beyond)
      return fc.long_bounds_name;
    return fc.bounds_name;
  }
  const DesignBounds& boundsFor(JumpFamily f, double distance, bool obstacle_task, bool over_task = false) const {
    return bounds.at(boundsName(f, distance, obstacle_task, over_task));
  }
};

// The yaw a spin turns on past its planned touchdown yaw at touchdown yaw rate `rate` (rad/s, about +z of W):
// config.spin_overshoot interpolated linearly in |rate| (from 0 at rate 0 to the first knot; past the last knot
// along the last segment), with the sign of the rate. 0 when the table is empty.
double spinOvershoot(const PlannerConfig& config, double rate);

}  // namespace jump::planner
