// The task's constants: plane, mirror sign, pushing pair, stance feet, landing and tuck postures, the
// touchdown pose, obstacles in the plane and the design bounds.
#include <cmath>
#include <limits>
#include <stdexcept>

#include "jump/composite_inertia.h"
#include "formulation/jump_model.h"

namespace jump::planner {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
// m: how far onto a raised landing surface the target must lie.
constexpr double kMinDeskLanding = 0.25;

double mirrorSign(const JumpTask& t) {
  switch (t.family) {
    case JumpFamily::kRearJump:
    case JumpFamily::kRightJump:
    case JumpFamily::kFrontFlip:
    case JumpFamily::kRightFlip: return -1.0;
    case JumpFamily::kYawSpin: return t.rotation < 0 ? -1.0 : 1.0;
    default: return 1.0;
  }
}

// Hip angle that puts the foot straight under the hip for a given knee angle (L1 sin h + L2 sin(h+k) = 0).
double hipUnderFoot(double l1, double l2, double knee) {
  return -std::atan2(l2 * std::sin(knee), l1 + l2 * std::cos(knee));
}

// Bounds of every layout entry; each must be set exactly once.
void designBounds(const DesignBounds& b, const PlannerConfig& cfg, const DesignLayout& ix, bool over,
                  std::vector<double>* lower, std::vector<double>* upper) {
  lower->assign(ix.dim, 0.0);
  upper->assign(ix.dim, 0.0);
  std::vector<bool> set(ix.dim, false);
  auto put = [&](int i, const Bound& bd) {
    if (!DesignLayout::has(i) || i >= ix.dim || set[i]) throw std::logic_error("design bounds layout mismatch");
    set[i] = true;
    (*lower)[i] = bd[0];
    (*upper)[i] = bd[1];
  };
  const int durations[3] = {ix.d1, ix.d2, ix.d3};
  for (size_t k = 0; k < b.d.size(); ++k) put(durations[k], b.d[k]);
  const std::vector<int> s1 = ix.state1(), td = ix.touchdown();
  if (s1.size() != b.s1.size() || td.size() != b.touchdown.size())
    throw std::logic_error("design bounds layout mismatch");
  for (size_t k = 0; k < s1.size(); ++k) put(s1[k], b.s1[k]);
  for (size_t k = 0; k < td.size(); ++k) put(td[k], b.touchdown[k]);
  put(ix.tuck, b.tuck);
  if (ix.hasShapes())
    for (int i : {ix.a1u, ix.a1z, ix.a2u, ix.a2z}) put(i, b.shape);
  if (ix.hasMomentShape()) put(ix.a1th, b.shape_rotation);
  if (ix.hasObstacleSwing()) {
    put(ix.tuck_rear, b.tuck);
    put(ix.hip_tuck_front, over ? cfg.over_tuck_hip_front : cfg.obstacle_tuck_hip_front);  // physical, sagittal
    put(ix.hip_tuck_rear, over ? cfg.over_tuck_hip_rear : cfg.obstacle_tuck_hip_rear);
    const Bound& lead = over ? cfg.over_untuck_lead : cfg.obstacle_untuck_lead;
    put(ix.lead_front, lead);
    put(ix.lead_rear, lead);
  }
  for (bool done : set)
    if (!done) throw std::logic_error("design bounds layout mismatch");
}

// Model kind, plane, signs, pushing pair and the stand.
void setFrame(const RobotModel& r, const PlannerConfig& cfg, const JumpTask& t, TaskSetup* s) {
  const ModelKind kind = t.family == JumpFamily::kYawSpin ? ModelKind::kYaw
                         : isFrontal(t.family)            ? ModelKind::kFrontal
                                                          : ModelKind::kSagittal;
  s->kind = kind;
  s->sigma = mirrorSign(t);
  s->kappa = kind == ModelKind::kFrontal ? -1.0 : 1.0;
  s->axis_u_W = kind == ModelKind::kFrontal ? Vec3::UnitY() : Vec3::UnitX();
  s->normal_W = kind == ModelKind::kSagittal  ? Vec3::UnitY()
                : kind == ModelKind::kFrontal ? Vec3::UnitX()
                                              : Vec3::UnitZ();
  const FamilyConfig& fc = cfg.family(t.family);
  s->push_leg = fc.push_last == PushPair::kLeg0 ? kFR : kRL;
  s->lift_leg = s->push_leg == kFR ? kRL : kFR;
  s->mass = r.mass;
  s->gravity = r.gravity;
  s->inertia = kind == ModelKind::kSagittal ? r.body_inertia_B.y()
               : kind == ModelKind::kFrontal ? r.body_inertia_B.x()
                                             : r.body_inertia_B.z();
  s->stand_z = r.standHeight();
}

// Stance feet where the stand puts them, the pair that lifts at T1 and each leg's share of its pair's force.
void setStanceFeet(const RobotModel& r, TaskSetup* s) {
  const Vec3 at_rest = Vec3::Zero();
  for (int leg = 0; leg < kNumLegs; ++leg) {
    LegPoints p;
    s->geom.compute(leg, r.standJointAngles(leg), &p);
    s->foot_W[leg] = Vec3(0, 0, s->stand_z) + p.foot;
    s->geom.compute(leg, r.standJointAngles(leg), &s->stand_points[leg], &at_rest);
  }
  const ModelKind kind = s->kind;
  const int lift_leg = s->lift_leg;
  s->lifts_at_T1.fill(false);
  if (kind != ModelKind::kYaw) {
    s->lifts_at_T1[lift_leg] = true;
    s->lifts_at_T1[kind == ModelKind::kSagittal ? (lift_leg == kFR ? kFL : kRR) : (lift_leg == kFR ? kRR : kFL)] = true;
  }
  s->pair_share.fill(0.5);
  if (kind == ModelKind::kFrontal) {
    const double xf = s->foot_W[kFR].x(), xr = s->foot_W[kRR].x();
    for (int leg = 0; leg < kNumLegs; ++leg)
      s->pair_share[leg] = frontSign(leg) > 0 ? -xr / (xf - xr) : xf / (xf - xr);
  }
}

// Stance inertia per phase: the stand's, or (frontal, effective) with the phase's feet planted.
void setStanceInertia(const PlannerConfig& cfg, const JumpTask& t, TaskSetup* s) {
  s->stance_inertia = {s->inertia, s->inertia};
  s->calibrate_stance_rotation = s->kind == ModelKind::kFrontal && cfg.frontal_effective_stance_inertia;
  s->multibody_stance2 = s->kind == ModelKind::kSagittal && cfg.multibody_stance2[static_cast<int>(t.family)];
  if (s->calibrate_stance_rotation) {
    std::array<bool, kNumLegs> planted;
    planted.fill(true);
    s->stance_inertia[0] = plantedInertia(*s, planted);
    for (int leg = 0; leg < kNumLegs; ++leg) planted[leg] = !s->lifts_at_T1[leg];
    s->stance_inertia[1] = plantedInertia(*s, planted);
  }
}

// Jumps over obstacles (not onto a desk, not flips) have their own landing posture, swing and bounds: a ground
// obstacle the whole robot passes, lying beyond the leading toes at the start and short of the trailing feet
// standing at the target (the window). Obstacles the trailing feet land short of keep the obstacle tasks'
// swing; one between the rear and front feet at the target is straddled. Front jumps only: the tuck-hip bounds
// are set for the front pair leading (a rear jump would need them mirrored; not done, rear jumps keep the
// obstacle swing).
void classifyObstacles(const RobotModel& r, const PlannerConfig& cfg, const JumpTask& t, bool obstacle_task,
                       TaskSetup* s) {
  s->over_obstacle = false;
  s->straddle_obstacle = false;
  const double sigma = s->sigma;
  if (!(obstacle_task && (cfg.over_enabled || cfg.straddle_enabled) && !isFlip(t.family) && t.landing_height <= 0 &&
        sigma > 0))
    return;
  double lead_foot = -kInf, trail_foot = kInf;  // canonical (sigma) x of the stand feet
  for (int leg = 0; leg < kNumLegs; ++leg) {
    lead_foot = std::max(lead_foot, sigma * s->foot_W[leg].x());
    trail_foot = std::min(trail_foot, sigma * s->foot_W[leg].x());
  }
  const double target = sigma * t.targetPosition(r).x();
  for (int i = 0; i < t.num_obstacles; ++i) {
    const Obstacle& o = t.obstacles[i];
    const double a = std::min(sigma * o.start, sigma * o.end), b = std::max(sigma * o.start, sigma * o.end);
    if (o.kind == Obstacle::Kind::kGround && a >= lead_foot && b <= target + trail_foot)
      s->over_obstacle = cfg.over_enabled;
    // Straddled: the front pair lands beyond it, the rear pair short of it.
    if (o.kind == Obstacle::Kind::kGround && a >= target + trail_foot && b <= target + lead_foot)
      s->straddle_obstacle = cfg.straddle_enabled;
  }
  if (s->over_obstacle) s->straddle_obstacle = false;
}

// Landing posture: knees straighter than the stand, feet ahead of the hips in the direction of travel
// (flips: spread front/rear or right/left), docs/formulation.md; full tuck per leg.
void setFlightPostures(const RobotModel& r, const PlannerConfig& cfg, const JumpTask& t, bool obstacle_task,
                       TaskSetup* s) {
  const double l1 = r.thigh_link_length, l2 = r.shank_link_length;
  const bool flip = isFlip(t.family);
  const double knee = s->over_obstacle ? cfg.over_landing_knee : cfg.landing_knee;
  const double hip0 = hipUnderFoot(l1, l2, knee);
  // Obstacle jumps land with the feet further ahead (the touchdown is aimed shorter by the larger lead).
  const double hip_forward = s->over_obstacle       ? cfg.over_landing_hip_forward
                             : s->straddle_obstacle ? cfg.straddle_landing_hip_forward
                             : obstacle_task && !flip ? cfg.obstacle_landing_hip_forward
                                                      : cfg.landing_hip_forward;
  for (int leg = 0; leg < kNumLegs; ++leg) {
    Vec3 q(0.0, hip0, knee);
    if (s->kind == ModelKind::kSagittal) {
      q[1] += flip ? frontSign(leg) * cfg.landing_hip_forward : s->sigma * hip_forward;
    } else if (s->kind == ModelKind::kFrontal) {
      q[0] = flip ? sideSign(leg) * cfg.landing_abad_outward : s->sigma * cfg.landing_abad_outward;
    }
    s->q_land[leg] = q;
    // Full tuck.
    Vec3 tq = s->kind == ModelKind::kFrontal ? cfg.tuck_side : (frontSign(leg) > 0 ? cfg.tuck_front : cfg.tuck_rear);
    tq[0] *= sideSign(leg);  // ab/ad given as for a left leg
    s->q_tuck[leg] = tq;
  }
}

// Touchdown pose: target along the axis and rotation; CoM height so that the lowest landing foot touches the
// landing surface. Aimed short of the target by the landing posture's mean foot lead along the axis: the
// landing controller settles the body over the feet, so the robot stands at the target (sim finding). Returns
// the target along the axis.
double setTouchdown(const RobotModel& r, const JumpTask& t, TaskSetup* s) {
  const Vec3 target = t.targetPosition(r);
  s->u3 = s->kind == ModelKind::kFrontal ? target.y() : s->kind == ModelKind::kSagittal ? target.x() : 0.0;
  const double target_u = s->u3;
  s->theta3 = t.rotation;
  const Mat3 R3 = s->rotation(s->theta3);
  double lowest = kInf;
  for (int leg = 0; leg < kNumLegs; ++leg) {
    LegPoints p;
    s->geom.compute(leg, s->q_land[leg], &p);
    lowest = std::min(lowest, (R3 * p.foot).z());
  }
  s->z3 = t.landing_height + r.foot_radius - lowest;
  if (s->kind == ModelKind::kYaw) return target_u;
  double lead = 0;
  for (int leg = 0; leg < kNumLegs; ++leg) {
    LegPoints pl, ps;
    s->geom.compute(leg, s->q_land[leg], &pl);
    s->geom.compute(leg, r.standJointAngles(leg), &ps);
    lead += ((R3 * pl.foot).dot(s->axis_u_W) - ps.foot.dot(s->axis_u_W)) / kNumLegs;
  }
  s->foot_lead = lead;
  s->u3 -= lead;
  return target_u;
}

// Obstacles in the plane, enlarged by the safety margin (paper Fig. 5), and the raised landing surface.
// target_u: the target along the axis (before the touchdown is aimed short).
void setObstacles(const PlannerConfig& cfg, const JumpTask& t, double target_u, TaskSetup* s) {
  const double m = cfg.obstacle_margin;
  for (int i = 0; i < t.num_obstacles; ++i) {
    const Obstacle& o = t.obstacles[i];
    Rect2 rect = o.kind == Obstacle::Kind::kGround ? Rect2{o.start - m, o.end + m, -kInf, o.height + m}
                                                   : Rect2{o.start - m, o.end + m, o.height - m, kInf};
    s->obstacles_nonfoot.push_back(rect);
    s->obstacles_foot.push_back(rect);
  }
  if (t.landing_height <= 0) return;
  s->has_desk = true;
  s->desk_height = t.landing_height;
  s->desk_start = t.landing_surface_start;
  s->desk_dir = s->u3 >= 0 ? 1.0 : -1.0;
  const Rect2 body = s->desk_dir > 0 ? Rect2{s->desk_start - m, kInf, -kInf, s->desk_height + m}
                                     : Rect2{-kInf, s->desk_start + m, -kInf, s->desk_height + m};
  Rect2 feet = body;
  feet.z_hi = s->desk_height;  // feet land on the top
  s->obstacles_nonfoot.push_back(body);
  s->obstacles_foot.push_back(feet);
  if (s->desk_dir * (target_u - s->desk_start) < kMinDeskLanding)
    throw std::invalid_argument("the landing point must lie at least 0.25 m onto the raised surface");
}

}  // namespace

TaskSetup::TaskSetup(const RobotModel& r, const PlannerConfig& cfg, const JumpTask& t)
    : robot(r), config(&cfg), geom(r), task(t), mass_model(r) {
  const std::string why = validateTask(t);
  if (!why.empty()) throw std::invalid_argument("invalid task: " + why);
  setFrame(r, cfg, t, this);
  setStanceFeet(r, this);
  setStanceInertia(cfg, t, this);
  const bool obstacle_task =
      cfg.obstacle_swing && kind == ModelKind::kSagittal && (t.num_obstacles > 0 || t.landing_height > 0);
  classifyObstacles(r, cfg, t, obstacle_task, this);
  setFlightPostures(r, cfg, t, obstacle_task, this);
  const double target_u = setTouchdown(r, t, this);
  setObstacles(cfg, t, target_u, this);
  stance_dt = kind == ModelKind::kFrontal && t.num_obstacles > 0 ? cfg.frontal_obstacle_stance_dt : cfg.stance_dt;
  // Design bounds (canonical orientation).
  obstacle_swing = obstacle_task;
  layout = planar() ? DesignLayout::planar(obstacle_swing) : DesignLayout::yaw();
  designBounds(cfg.boundsFor(t.family, t.distance, obstacle_swing, over_obstacle), cfg, layout, over_obstacle, &lower, &upper);
  landed_rest = landedRest(*this);
}

double plantedInertia(const TaskSetup& s, const std::array<bool, kNumLegs>& planted) {
  std::array<Vec3, kNumLegs> q{}, qd{};
  PlanarState turning;
  turning.z = s.stand_z;
  turning.dtheta = 1.0;  // rad/s about the normal, CoM at rest
  for (int leg = 0; leg < kNumLegs; ++leg) {
    q[leg] = s.robot.standJointAngles(leg);
    qd[leg].setZero();
    if (!planted[leg]) continue;
    LegPoints pts;
    double excess;
    stanceLeg(s, turning, leg, &q[leg], &qd[leg], &pts, &excess);
  }
  double I, h;
  compositeAboutNormal(s, q, qd, &I, &h);
  return I + h / turning.dtheta;
}

}  // namespace jump::planner
