// Reads and validates config/planner/default.yaml: every problem is collected, then one ConfigError lists
// them all.
#include "jump_planner/planner_config.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <utility>

#include "jump/config_dir.h"
#include "jump/yaml_fields.h"

namespace jump::planner {
namespace {

constexpr const char* kGroupNames[kNumConstraintGroups] = {"contact_force", "friction_cone", "joint_angle",
                                                           "joint_speed",   "joint_torque",  "joint_height",
                                                           "obstacle",      "validity",      "leg_clearance"};

}  // namespace

const char* constraintGroupName(ConstraintGroup g) { return kGroupNames[static_cast<int>(g)]; }

bool constraintGroupFromName(const std::string& name, ConstraintGroup* out) {
  for (int i = 0; i < kNumConstraintGroups; ++i)
    if (name == kGroupNames[i]) {
      *out = static_cast<ConstraintGroup>(i);
      return true;
    }
  return false;
}

const char* fitnessModeName(FitnessMode m) {
  switch (m) {
    case FitnessMode::kPriority: return "priority";
    case FitnessMode::kFlatPenalty: return "flat_penalty";
    case FitnessMode::kFeasibilityRules: return "feasibility_rules";
  }
  return "?";
}

FitnessMode fitnessModeFromName(const std::string& name) {
  if (name == "priority") return FitnessMode::kPriority;
  if (name == "flat_penalty") return FitnessMode::kFlatPenalty;
  if (name == "feasibility_rules") return FitnessMode::kFeasibilityRules;
  throw std::invalid_argument("unknown fitness mode '" + name + "' (known: priority, flat_penalty, feasibility_rules)");
}

std::string defaultPlannerConfigPath() { return ::jump::configDir() + "/planner/default.yaml"; }

namespace {

using Order = YamlFieldReader::PairOrder;
constexpr double kBig = 1e9;
constexpr double kAnyBound = 1e6;  // design bounds: any finite pair

void readFitness(YamlFieldReader& r, const YAML::Node& root, PlannerConfig* cfg) {
  const YAML::Node n = r.section(root, "fitness");
  const std::string mode = r.text(n, "mode");
  try {
    if (r.has(n, "mode")) cfg->mode = fitnessModeFromName(mode);
  } catch (const std::invalid_argument& e) {
    r.error(r.name(n, "mode") + ": " + e.what());
  }
  cfg->beta = r.scalar(n, "beta", 1.0, kBig);
  const std::vector<std::string> tiers = r.texts(n, "tiers");
  const std::string where = r.name(n, "tiers");
  if (r.has(n, "tiers") && tiers.size() != static_cast<size_t>(kNumConstraintGroups))
    r.error(where + ": must list all " + std::to_string(kNumConstraintGroups) + " constraint groups once");
  std::array<bool, kNumConstraintGroups> seen{};
  for (size_t i = 0; i < tiers.size() && i < static_cast<size_t>(kNumConstraintGroups); ++i) {
    ConstraintGroup g;
    if (!constraintGroupFromName(tiers[i], &g)) {
      r.error(where + ": unknown group '" + tiers[i] + "'");
      continue;
    }
    if (seen[static_cast<int>(g)]) r.error(where + ": group '" + tiers[i] + "' listed twice");
    seen[static_cast<int>(g)] = true;
    cfg->tiers[i] = g;
    cfg->tier_of[static_cast<int>(g)] = static_cast<int>(i);
  }
  const YAML::Node weights = r.section(n, "flat_weights");
  for (int g = 0; g < kNumConstraintGroups; ++g) cfg->flat_weights[g] = r.scalar(weights, kGroupNames[g], 0.0, kBig);
}

void readMargins(YamlFieldReader& r, const YAML::Node& root, PlannerConfig* cfg) {
  const YAML::Node n = r.section(root, "margins");
  cfg->mu_plan = r.scalar(n, "mu_plan", 0.05, 2.0);
  cfg->f_zmin = r.scalar(n, "f_zmin", 0.0, 200.0);
  cfg->f_zmin_fade = r.scalar(n, "f_zmin_fade", 0.0, 0.2);
  cfg->torque_fraction = r.scalar(n, "torque_fraction", 0.1, 1.0);
  cfg->speed_fraction = r.scalar(n, "speed_fraction", 0.1, 1.0);
  cfg->z_min = r.scalar(n, "z_min", 0.0, 0.3);
  cfg->obstacle_margin = r.scalar(n, "obstacle_margin", 0.0, 0.3);
  cfg->leg_clearance = r.scalar(n, "leg_clearance", 0.0, 0.1);
  cfg->thigh_radius = r.scalar(n, "thigh_radius", 0.0, 0.1);
  cfg->shank_radius = r.scalar(n, "shank_radius", 0.0, 0.1);
  cfg->max_body_speed = r.scalar(n, "max_body_speed", 0.5, 50.0);
  cfg->max_body_rate = r.scalar(n, "max_body_rate", 1.0, 200.0);
  cfg->absurd_joint_speed_factor = r.scalar(n, "absurd_joint_speed_factor", 1.0, 100.0);
  cfg->max_force_rate = r.scalar(n, "max_force_rate", 100.0, kBig);
}

void readSampling(YamlFieldReader& r, const YAML::Node& root, PlannerConfig* cfg) {
  const YAML::Node n = r.section(root, "sampling");
  cfg->stance_dt = r.scalar(n, "stance_dt", 0.0005, 0.02);
  cfg->flight_dt = r.scalar(n, "flight_dt", 0.0005, 0.02);
  cfg->final_dt = r.scalar(n, "final_dt", 0.0002, 0.005);
  cfg->coarse_tightening = r.scalar(n, "coarse_tightening", 0.0, 0.2);
  cfg->frame_rate_hz = r.scalar(n, "frame_rate_hz", 10.0, 2000.0);
  cfg->flight_rotation_intervals =
      static_cast<int>(r.integer(n, "flight_rotation_intervals", 4, 1000, cfg->flight_rotation_intervals));
  if (cfg->flight_rotation_intervals % 2) r.error(r.name(n, "flight_rotation_intervals") + ": must be even (Simpson)");
}

void readStance(YamlFieldReader& r, const YAML::Node& root, PlannerConfig* cfg) {
  const YAML::Node n = r.section(root, "stance");
  cfg->frontal_effective_stance_inertia =
      r.choice(n, "frontal_roll_inertia", {"effective", "rigid_body"}) == "effective";
  const YAML::Node pitch = r.section(n, "sagittal_pitch_inertia");
  for (const JumpFamily f :
       {JumpFamily::kFrontJump, JumpFamily::kRearJump, JumpFamily::kBackFlip, JumpFamily::kFrontFlip}) {
    cfg->multibody_stance2[static_cast<int>(f)] =
        r.choice(pitch, familyName(f), {"rigid_body", "multibody"}) == "multibody";
  }
}

// [touchdown yaw rate rad/s, overshoot rad] knots, rates increasing, overshoot not decreasing (empty = aim at the
// target).
void readSpinOvershoot(YamlFieldReader& r, const YAML::Node& swing, PlannerConfig* cfg) {
  const std::vector<std::array<double, 2>> knots = r.pairList(swing, "spin_overshoot", -kBig, kBig, Order::kAny);
  for (size_t i = 0; i < knots.size(); ++i) {
    const std::array<double, 2>& k = knots[i];
    const std::string at = r.name(swing, "spin_overshoot") + "[" + std::to_string(i) + "]";
    if (k[0] <= 0 || k[0] > 100 || k[1] < 0 || k[1] > 10) {
      r.error(at + ": rate must be in (0, 100] rad/s and overshoot in [0, 10] rad");
    } else if (!cfg->spin_overshoot.empty() && k[0] <= cfg->spin_overshoot.back()[0]) {
      r.error(at + ": rates must increase");
    } else if (!cfg->spin_overshoot.empty() && k[1] < cfg->spin_overshoot.back()[1]) {
      r.error(at + ": overshoot must not decrease with the rate");
    }
    cfg->spin_overshoot.push_back(k);
  }
}

void readSwing(YamlFieldReader& r, const YAML::Node& root, PlannerConfig* cfg) {
  const YAML::Node n = r.section(root, "swing");
  cfg->tuck_ramp = r.scalar(n, "tuck_ramp", 0.01, 0.5);
  cfg->untuck_lead = r.scalar(n, "untuck_lead", 0.0, 0.5);
  cfg->untuck_ramp = r.scalar(n, "untuck_ramp", 0.01, 0.5);
  cfg->landing_hip_forward = r.scalar(n, "landing_hip_forward", -1.0, 1.0);
  cfg->landing_knee = r.scalar(n, "landing_knee", 0.3, 2.7);
  cfg->landing_abad_outward = r.scalar(n, "landing_abad_outward", -0.8, 0.8);
  readSpinOvershoot(r, n, cfg);
  cfg->tuck_front = r.vec3(n, "tuck_front", -2 * M_PI, 2 * M_PI);
  cfg->tuck_rear = r.vec3(n, "tuck_rear", -2 * M_PI, 2 * M_PI);
  cfg->tuck_side = r.vec3(n, "tuck_side", -2 * M_PI, 2 * M_PI);
  if (cfg->untuck_ramp > cfg->untuck_lead + 1e-9) r.error(r.name(n, "untuck_ramp") + ": must not exceed untuck_lead");
}

// One [lower, upper] pair in a list of one, lower > 0 (s before touchdown).
Bound readUntuckLead(YamlFieldReader& r, const YAML::Node& n) {
  const Bound b = r.pairs(n, "untuck_lead", 1, 0.0, kAnyBound)[0];
  if (b[0] <= 0.0) r.error(r.name(n, "untuck_lead") + ": must be positive");
  return b;
}

// obstacle_swing, but for its bounds classes (readBoundsClasses, after the bounds).
void readObstacleSwing(YamlFieldReader& r, const YAML::Node& root, PlannerConfig* cfg) {
  const YAML::Node n = r.section(root, "obstacle_swing");
  cfg->obstacle_swing = r.flag(n, "enabled");
  const auto hips = r.pairs(n, "tuck_hip", 2, -kAnyBound, kAnyBound);
  cfg->obstacle_tuck_hip_front = hips[0];
  cfg->obstacle_tuck_hip_rear = hips[1];
  cfg->obstacle_untuck_lead = readUntuckLead(r, n);
  cfg->obstacle_budget_factor = r.scalar(n, "budget_factor", 0.1, 100.0);
  cfg->obstacle_landing_hip_forward = r.scalar(n, "landing_hip_forward", -1.0, 1.0);
  // Jumps over obstacles (optional block: absent = off, obstacle tasks all behave alike).
  if (r.has(n, "over")) {
    const YAML::Node over = r.section(n, "over");
    cfg->over_enabled = true;
    cfg->over_landing_hip_forward = r.scalar(over, "landing_hip_forward", -1.0, 1.0);
    cfg->over_landing_knee = r.scalar(over, "landing_knee", 0.3, 2.7);
    cfg->over_untuck_lead = readUntuckLead(r, over);
    const auto over_hips = r.pairs(over, "tuck_hip", 2, -kAnyBound, kAnyBound);
    cfg->over_tuck_hip_front = over_hips[0];
    cfg->over_tuck_hip_rear = over_hips[1];
    cfg->over_tuck_hip_ramp_factor = r.scalar(over, "tuck_hip_ramp_factor", 1.0, 5.0);
  }
  // Straddled ground obstacles (optional block: absent = off, they keep landing_hip_forward above).
  if (r.has(n, "straddle")) {
    const YAML::Node straddle = r.section(n, "straddle");
    cfg->straddle_enabled = true;
    cfg->straddle_landing_hip_forward = r.scalar(straddle, "landing_hip_forward", -1.0, 1.0);
  }
}

DesignBounds readDesignBounds(YamlFieldReader& r, const YAML::Node& bounds, const std::string& name) {
  const YAML::Node n = r.section(bounds, name.c_str());
  const bool yaw = name == "yaw";
  DesignBounds b;
  const auto d = r.pairs(n, "d", 3, -kAnyBound, kAnyBound);
  for (int i = 0; i < 3; ++i) b.d[i] = d[i];
  for (int i = 0; i < 3; ++i)
    if (b.d[i][0] <= 0.0) r.error(r.name(n, "d") + ": durations must be positive");
  b.s1 = r.pairs(n, "s1", yaw ? 4 : 6, -kAnyBound, kAnyBound);
  b.touchdown = r.pairs(n, "touchdown", yaw ? 2 : 3, -kAnyBound, kAnyBound);
  b.tuck = r.pair(n, "tuck", 0.0, 1.0, Order::kNotAbove);
  if (!yaw) {
    b.shape = r.pair(n, "shape", -kAnyBound, kAnyBound, Order::kNotAbove);
    b.shape_rotation = r.pair(n, "shape_rotation", -kAnyBound, kAnyBound, Order::kNotAbove);
  }
  return b;
}

// Obstacle tasks' bounds classes (family class -> obstacle class), and those of jumps over obstacles.
void readBoundsClasses(YamlFieldReader& r, const YAML::Node& swing, PlannerConfig* cfg) {
  const std::pair<YAML::Node, std::map<std::string, std::string>*> maps[] = {
      {swing, &cfg->obstacle_bounds},
      {cfg->over_enabled ? YAML::Node(swing["over"]) : YAML::Node(), &cfg->over_bounds}};
  for (const auto& [parent, out] : maps) {
    if (!r.has(parent, "bounds")) continue;
    const YAML::Node classes = r.section(parent, "bounds");
    for (const std::string& from : r.keys(classes)) {
      const std::string to = r.text(classes, from.c_str());
      const std::string where = r.name(classes, from.c_str());
      if (!cfg->bounds.count(from) || !cfg->bounds.count(to))
        r.error(where + ": must map an entry of 'bounds' to another");
      else if (cfg->bounds.at(from).s1.size() != cfg->bounds.at(to).s1.size())
        r.error(where + ": both classes need the same layout");
      else
        (*out)[from] = to;
    }
  }
}

// families.<family>.long_bounds (optional): {beyond: m, bounds: a class of the family's layout}.
void readLongBounds(YamlFieldReader& r, const YAML::Node& n, JumpFamily fam, const PlannerConfig& cfg,
                    FamilyConfig* fc) {
  if (!r.has(n, "long_bounds")) return;
  const YAML::Node lb = r.section(n, "long_bounds");
  const std::string where = r.name(lb, "bounds");
  if (fam == JumpFamily::kYawSpin) r.error(r.name(n, "long_bounds") + ": yaw_spin lands where it starts");
  fc->long_beyond = r.scalar(lb, "beyond", 0.05, 5.0);
  fc->long_bounds_name = r.text(lb, "bounds");
  if (!cfg.bounds.count(fc->long_bounds_name))
    r.error(where + ": names no entry of 'bounds'");
  else if (cfg.bounds.count(fc->bounds_name) &&
           cfg.bounds.at(fc->bounds_name).s1.size() != cfg.bounds.at(fc->long_bounds_name).s1.size())
    r.error(where + ": needs the layout of the family's class");
}

FamilyConfig readFamily(YamlFieldReader& r, const YAML::Node& families, JumpFamily fam, const PlannerConfig& cfg) {
  const YAML::Node n = r.section(families, familyName(fam));
  FamilyConfig fc;
  const std::string push = r.text(n, "push_last");
  const std::string where = r.name(n, "push_last");
  const bool frontal = isFrontal(fam);
  if (fam == JumpFamily::kYawSpin) {
    if (push != "all") r.error(where + ": yaw_spin pushes with all feet: 'all'");
    fc.push_last = PushPair::kAll;
  } else if (push == (frontal ? "right" : "front")) {
    fc.push_last = PushPair::kLeg0;
  } else if (push == (frontal ? "left" : "rear")) {
    fc.push_last = PushPair::kLeg3;
  } else {
    r.error(where + (frontal ? ": must be 'left' or 'right'" : ": must be 'front' or 'rear'"));
  }
  fc.bounds_name = r.text(n, "bounds");
  const std::string bounds = r.name(n, "bounds");
  if (!fc.bounds_name.empty() && !cfg.bounds.count(fc.bounds_name))
    r.error(bounds + ": names no entry of 'bounds'");
  else if (cfg.bounds.count(fc.bounds_name) &&
           (fam == JumpFamily::kYawSpin) != (cfg.bounds.at(fc.bounds_name).s1.size() == 4))
    r.error(bounds + ": yaw_spin needs the yaw bounds layout, the others the planar one");
  readLongBounds(r, n, fam, cfg, &fc);
  return fc;
}

void readSolver(YamlFieldReader& r, const YAML::Node& root, PlannerConfig* cfg) {
  const YAML::Node n = r.section(root, "solver");
  cfg->default_solver = r.text(n, "default");
  cfg->budget = static_cast<long>(r.integer(n, "budget", 100, 1000000000LL, cfg->budget));
  cfg->population = static_cast<int>(r.integer(n, "population", 0, 100000, cfg->population));
  cfg->stagnation = static_cast<long>(r.integer(n, "stagnation", 0, 1000000000LL, cfg->stagnation));
}

// Optional section: config copies without it plan warm starts with the solver's own population.
void readWarmStart(YamlFieldReader& r, const YAML::Node& root, PlannerConfig* cfg) {
  if (!r.has(root, "warm_start")) return;
  const YAML::Node n = r.section(root, "warm_start");
  cfg->warm_count = static_cast<int>(r.integer(n, "count", 1, 1000, cfg->warm_count));
  cfg->warm_population = static_cast<int>(r.integer(n, "population", 0, 100000, cfg->warm_population));
  if (cfg->warm_population > 0 && cfg->warm_population < 8)
    r.error(r.name(n, "population") + ": 0 (the solver's rule) or at least 8");
  cfg->warm_seeded_fraction = r.scalar(n, "seeded_fraction", 0.0, 1.0);
  const std::array<double, 2> spread = r.pair(n, "spread", 1e-6, 1.0, YamlFieldReader::PairOrder::kNotAbove);
  cfg->warm_spread_min = spread[0];
  cfg->warm_spread_max = spread[1];
  cfg->warm_budget = static_cast<long>(r.integer(n, "budget", 0, 1000000000LL, cfg->warm_budget));
  cfg->warm_patience = static_cast<long>(r.integer(n, "patience", 0, 1000000000LL, cfg->warm_patience));
}

}  // namespace

std::shared_ptr<const PlannerConfig> loadPlannerConfig(const std::string& path) {
  const YAML::Node root = loadYamlFile("planner config", path);
  YamlFieldReader r("planner config", path);
  auto cfg = std::make_shared<PlannerConfig>();
  cfg->source = path;
  readFitness(r, root, cfg.get());
  readMargins(r, root, cfg.get());
  readSampling(r, root, cfg.get());
  readStance(r, root, cfg.get());
  readSwing(r, root, cfg.get());
  readObstacleSwing(r, root, cfg.get());
  // Frontal obstacle tasks (optional section: older config copies without it keep working).
  if (r.has(root, "frontal_obstacle")) {
    const YAML::Node n = r.section(root, "frontal_obstacle");
    if (r.has(n, "stance_dt")) cfg->frontal_obstacle_stance_dt = r.scalar(n, "stance_dt", 0.0005, 0.02);
  }
  // Design bounds per class, by name.
  const YAML::Node bounds = r.section(root, "bounds");
  for (const std::string& name : r.keys(bounds)) cfg->bounds[name] = readDesignBounds(r, bounds, name);
  if (r.has(root, "obstacle_swing")) readBoundsClasses(r, root["obstacle_swing"], cfg.get());
  const YAML::Node families = r.section(root, "families");
  for (int f = 0; f < kNumFamilies; ++f) cfg->families[f] = readFamily(r, families, static_cast<JumpFamily>(f), *cfg);
  readSolver(r, root, cfg.get());
  readWarmStart(r, root, cfg.get());
  r.rejectUnknownKeys();
  r.finish();
  return cfg;
}

double spinOvershoot(const PlannerConfig& config, double rate) {
  const auto& t = config.spin_overshoot;
  if (t.empty()) return 0.0;
  const double w = std::abs(rate);
  size_t i = 0;  // segment [i, i + 1] of the knots with (0, 0) prepended at index 0
  const auto knot = [&](size_t k) { return k == 0 ? std::array<double, 2>{0.0, 0.0} : t[k - 1]; };
  while (i + 1 < t.size() && w > knot(i + 1)[0]) ++i;
  const std::array<double, 2> a = knot(i), b = knot(i + 1);
  const double v = a[1] + (b[1] - a[1]) * (w - a[0]) / (b[0] - a[0]);
  return std::copysign(std::max(0.0, v), rate);
}

}  // namespace jump::planner
