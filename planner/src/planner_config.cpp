// Reads and validates config/planner/default.yaml: every problem is collected, then one ConfigError lists
// them all.
#include "jump_planner/planner_config.h"
#include "jump/config_dir.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <sstream>

namespace jump::planner {
namespace {

constexpr const char* kGroupNames[kNumConstraintGroups] = {"contact_force", "friction_cone", "joint_angle",
                                                           "joint_speed",   "joint_torque",  "joint_height",
                                                           "obstacle",      "validity",      "leg_clearance"};

class Reader {
 public:
  Reader(YAML::Node root, std::string path) : root_(std::move(root)), path_(std::move(path)) {}

  YAML::Node node(const std::string& dotted) const {
    std::vector<std::string> parts;
    std::stringstream ss(dotted);
    std::string part;
    while (std::getline(ss, part, '.')) parts.push_back(part);
    return descend(root_, parts, 0);
  }
  static YAML::Node descend(const YAML::Node& n, const std::vector<std::string>& parts, size_t i) {
    if (i == parts.size()) return n;
    if (!n.IsMap()) return YAML::Node(YAML::NodeType::Undefined);
    const YAML::Node child = n[parts[i]];
    if (!child) return YAML::Node(YAML::NodeType::Undefined);
    return descend(child, parts, i + 1);
  }
  double number(const std::string& key, double lo, double hi) {
    const YAML::Node n = node(key);
    if (!n) return fail(key, "missing"), lo;
    try {
      const double v = n.as<double>();
      if (!std::isfinite(v) || v < lo || v > hi) {
        std::ostringstream os;
        os << "must be in [" << lo << ", " << hi << "], got " << v;
        fail(key, os.str());
        return lo;  // refused anyway; an in-range value keeps the conversions to int and long below defined
      }
      return v;
    } catch (const YAML::Exception&) {
      fail(key, "must be a number");
      return lo;
    }
  }
  std::string text(const std::string& key) {
    const YAML::Node n = node(key);
    if (!n) return fail(key, "missing"), "";
    try {
      return n.as<std::string>();
    } catch (const YAML::Exception&) {
      fail(key, "must be a string");
      return "";
    }
  }
  Vec3 vec3(const std::string& key) {
    const YAML::Node n = node(key);
    if (!n || !n.IsSequence() || n.size() != 3) return fail(key, "must be a list of 3 numbers"), Vec3::Zero();
    try {
      return Vec3(n[0].as<double>(), n[1].as<double>(), n[2].as<double>());
    } catch (const YAML::Exception&) {
      fail(key, "must be a list of 3 numbers");
      return Vec3::Zero();
    }
  }
  std::vector<Bound> bounds(const std::string& key, size_t count) {
    std::vector<Bound> out(count, Bound{0.0, 0.0});
    const YAML::Node n = node(key);
    if (!n || !n.IsSequence() || n.size() != count) {
      fail(key, "must be a list of " + std::to_string(count) + " [lower, upper] pairs");
      return out;
    }
    for (size_t i = 0; i < count; ++i) {
      try {
        if (!n[i].IsSequence() || n[i].size() != 2) throw YAML::Exception(YAML::Mark(), "pair");
        out[i] = {n[i][0].as<double>(), n[i][1].as<double>()};
        if (!(out[i][0] < out[i][1]) || !std::isfinite(out[i][0]) || !std::isfinite(out[i][1]))
          fail(key + "[" + std::to_string(i) + "]", "lower must be below upper");
      } catch (const YAML::Exception&) {
        fail(key + "[" + std::to_string(i) + "]", "must be a [lower, upper] pair of numbers");
      }
    }
    return out;
  }
  void fail(const std::string& key, const std::string& why) { problems_.push_back(key + ": " + why); }
  void finish() const {
    if (problems_.empty()) return;
    std::string msg = "planner config " + path_ + " is invalid:";
    for (const auto& p : problems_) msg += "\n  - " + p;
    throw ConfigError(msg);
  }

 private:
  YAML::Node root_;
  std::string path_;
  std::vector<std::string> problems_;
};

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

std::shared_ptr<const PlannerConfig> loadPlannerConfig(const std::string& path) {
  YAML::Node root;
  try {
    root = YAML::LoadFile(path);
  } catch (const YAML::Exception& e) {
    throw ConfigError("cannot read planner config " + path + ": " + e.what());
  }
  auto cfg = std::make_shared<PlannerConfig>();
  cfg->source = path;
  Reader r(root, path);

  // Fitness and the tier table.
  try {
    cfg->mode = fitnessModeFromName(r.text("fitness.mode"));
  } catch (const std::invalid_argument& e) {
    r.fail("fitness.mode", e.what());
  }
  cfg->beta = r.number("fitness.beta", 1.0, 1e9);
  const YAML::Node tiers = r.node("fitness.tiers");
  if (!tiers || !tiers.IsSequence() || tiers.size() != kNumConstraintGroups) {
    r.fail("fitness.tiers", "must list all " + std::to_string(kNumConstraintGroups) + " constraint groups once");
  } else {
    std::array<bool, kNumConstraintGroups> seen{};
    for (int i = 0; i < kNumConstraintGroups; ++i) {
      ConstraintGroup g;
      const std::string name = tiers[i].as<std::string>("");
      if (!constraintGroupFromName(name, &g)) {
        r.fail("fitness.tiers", "unknown group '" + name + "'");
        continue;
      }
      if (seen[static_cast<int>(g)]) r.fail("fitness.tiers", "group '" + name + "' listed twice");
      seen[static_cast<int>(g)] = true;
      cfg->tiers[i] = g;
      cfg->tier_of[static_cast<int>(g)] = i;
    }
  }
  for (int g = 0; g < kNumConstraintGroups; ++g)
    cfg->flat_weights[g] = r.number(std::string("fitness.flat_weights.") + kGroupNames[g], 0.0, 1e9);

  // Margins.
  cfg->mu_plan = r.number("margins.mu_plan", 0.05, 2.0);
  cfg->f_zmin = r.number("margins.f_zmin", 0.0, 200.0);
  cfg->f_zmin_fade = r.number("margins.f_zmin_fade", 0.0, 0.2);
  cfg->torque_fraction = r.number("margins.torque_fraction", 0.1, 1.0);
  cfg->speed_fraction = r.number("margins.speed_fraction", 0.1, 1.0);
  cfg->z_min = r.number("margins.z_min", 0.0, 0.3);
  cfg->obstacle_margin = r.number("margins.obstacle_margin", 0.0, 0.3);
  cfg->leg_clearance = r.number("margins.leg_clearance", 0.0, 0.1);
  cfg->thigh_radius = r.number("margins.thigh_radius", 0.0, 0.1);
  cfg->shank_radius = r.number("margins.shank_radius", 0.0, 0.1);
  cfg->max_body_speed = r.number("margins.max_body_speed", 0.5, 50.0);
  cfg->max_body_rate = r.number("margins.max_body_rate", 1.0, 200.0);
  cfg->absurd_joint_speed_factor = r.number("margins.absurd_joint_speed_factor", 1.0, 100.0);
  cfg->max_force_rate = r.number("margins.max_force_rate", 100.0, 1e9);

  // Sampling.
  cfg->stance_dt = r.number("sampling.stance_dt", 0.0005, 0.02);
  cfg->flight_dt = r.number("sampling.flight_dt", 0.0005, 0.02);
  cfg->final_dt = r.number("sampling.final_dt", 0.0002, 0.005);
  cfg->coarse_tightening = r.number("sampling.coarse_tightening", 0.0, 0.2);
  cfg->frame_rate_hz = r.number("sampling.frame_rate_hz", 10.0, 2000.0);
  const double intervals = r.number("sampling.flight_rotation_intervals", 4, 1000);
  cfg->flight_rotation_intervals = static_cast<int>(intervals);
  if (cfg->flight_rotation_intervals % 2) r.fail("sampling.flight_rotation_intervals", "must be even (Simpson)");

  // Stance.
  {
    const std::string m = r.text("stance.frontal_roll_inertia");
    if (m == "effective") cfg->frontal_effective_stance_inertia = true;
    else if (m == "rigid_body") cfg->frontal_effective_stance_inertia = false;
    else r.fail("stance.frontal_roll_inertia", "must be effective or rigid_body, got '" + m + "'");
    for (const JumpFamily f : {JumpFamily::kFrontJump, JumpFamily::kRearJump, JumpFamily::kBackFlip,
                               JumpFamily::kFrontFlip}) {
      const std::string key = std::string("stance.sagittal_pitch_inertia.") + familyName(f);
      const std::string s = r.text(key);
      bool& flag = cfg->multibody_stance2[static_cast<int>(f)];
      if (s == "multibody") flag = true;
      else if (s == "rigid_body") flag = false;
      else r.fail(key, "must be multibody or rigid_body, got '" + s + "'");
    }
  }

  // Swing.
  cfg->tuck_ramp = r.number("swing.tuck_ramp", 0.01, 0.5);
  cfg->untuck_lead = r.number("swing.untuck_lead", 0.0, 0.5);
  cfg->untuck_ramp = r.number("swing.untuck_ramp", 0.01, 0.5);
  cfg->landing_hip_forward = r.number("swing.landing_hip_forward", -1.0, 1.0);
  cfg->landing_knee = r.number("swing.landing_knee", 0.3, 2.7);
  cfg->landing_abad_outward = r.number("swing.landing_abad_outward", -0.8, 0.8);
  {
    const std::string key = "swing.spin_overshoot";
    const YAML::Node n = r.node(key);
    if (!n || !n.IsSequence()) {
      r.fail(key, "must be a list of [touchdown yaw rate rad/s, overshoot rad] pairs (empty = aim at the target)");
    } else {
      for (size_t i = 0; i < n.size(); ++i) {
        const std::string at = key + "[" + std::to_string(i) + "]";
        try {
          if (!n[i].IsSequence() || n[i].size() != 2) throw YAML::Exception(YAML::Mark(), "pair");
          const std::array<double, 2> k{n[i][0].as<double>(), n[i][1].as<double>()};
          if (!std::isfinite(k[0]) || !std::isfinite(k[1]) || k[0] <= 0 || k[0] > 100 || k[1] < 0 || k[1] > 10) {
            r.fail(at, "rate must be in (0, 100] rad/s and overshoot in [0, 10] rad");
          } else if (!cfg->spin_overshoot.empty() && k[0] <= cfg->spin_overshoot.back()[0]) {
            r.fail(at, "rates must increase");
          } else if (!cfg->spin_overshoot.empty() && k[1] < cfg->spin_overshoot.back()[1]) {
            r.fail(at, "overshoot must not decrease with the rate");
          }
          cfg->spin_overshoot.push_back(k);
        } catch (const YAML::Exception&) {
          r.fail(at, "must be a [rate, overshoot] pair of numbers");
        }
      }
    }
  }
  cfg->tuck_front = r.vec3("swing.tuck_front");
  cfg->tuck_rear = r.vec3("swing.tuck_rear");
  cfg->tuck_side = r.vec3("swing.tuck_side");
  if (cfg->untuck_ramp > cfg->untuck_lead + 1e-9) r.fail("swing.untuck_ramp", "must not exceed untuck_lead");

  // Obstacle swing (sagittal obstacle tasks).
  {
    const YAML::Node en = r.node("obstacle_swing.enabled");
    if (!en || !en.IsScalar()) {
      r.fail("obstacle_swing.enabled", "must be true or false");
    } else {
      try {
        cfg->obstacle_swing = en.as<bool>();
      } catch (const YAML::Exception&) {
        r.fail("obstacle_swing.enabled", "must be true or false");
      }
    }
    const auto hips = r.bounds("obstacle_swing.tuck_hip", 2);
    cfg->obstacle_tuck_hip_front = hips[0];
    cfg->obstacle_tuck_hip_rear = hips[1];
    cfg->obstacle_untuck_lead = r.bounds("obstacle_swing.untuck_lead", 1)[0];
    if (cfg->obstacle_untuck_lead[0] <= 0.0) r.fail("obstacle_swing.untuck_lead", "must be positive");
    cfg->obstacle_budget_factor = r.number("obstacle_swing.budget_factor", 0.1, 100.0);
    cfg->obstacle_landing_hip_forward = r.number("obstacle_swing.landing_hip_forward", -1.0, 1.0);
    // Jumps over obstacles (optional block: absent = off, obstacle tasks all behave alike).
    if (r.node("obstacle_swing.over")) {
      cfg->over_enabled = true;
      cfg->over_landing_hip_forward = r.number("obstacle_swing.over.landing_hip_forward", -1.0, 1.0);
      cfg->over_landing_knee = r.number("obstacle_swing.over.landing_knee", 0.3, 2.7);
      cfg->over_untuck_lead = r.bounds("obstacle_swing.over.untuck_lead", 1)[0];
      if (cfg->over_untuck_lead[0] <= 0.0) r.fail("obstacle_swing.over.untuck_lead", "must be positive");
      const auto over_hips = r.bounds("obstacle_swing.over.tuck_hip", 2);
      cfg->over_tuck_hip_front = over_hips[0];
      cfg->over_tuck_hip_rear = over_hips[1];
      cfg->over_tuck_hip_ramp_factor = r.number("obstacle_swing.over.tuck_hip_ramp_factor", 1.0, 5.0);
    }
    // Straddled ground obstacles (optional block: absent = off, they keep landing_hip_forward above).
    if (r.node("obstacle_swing.straddle")) {
      cfg->straddle_enabled = true;
      cfg->straddle_landing_hip_forward = r.number("obstacle_swing.straddle.landing_hip_forward", -1.0, 1.0);
    }
  }

  // Frontal obstacle tasks (optional section: older config copies without it keep working).
  if (r.node("frontal_obstacle.stance_dt"))
    cfg->frontal_obstacle_stance_dt = r.number("frontal_obstacle.stance_dt", 0.0005, 0.02);

  // Design bounds per class.
  const YAML::Node bnodes = r.node("bounds");
  if (!bnodes || !bnodes.IsMap()) {
    r.fail("bounds", "missing");
  } else {
    for (const auto& kv : bnodes) {
      const std::string name = kv.first.as<std::string>();
      const bool yaw = name == "yaw";
      DesignBounds b;
      const auto d = r.bounds("bounds." + name + ".d", 3);
      for (int i = 0; i < 3; ++i) b.d[i] = d[i];
      for (int i = 0; i < 3; ++i)
        if (b.d[i][0] <= 0.0) r.fail("bounds." + name + ".d", "durations must be positive");
      b.s1 = r.bounds("bounds." + name + ".s1", yaw ? 4 : 6);
      b.touchdown = r.bounds("bounds." + name + ".touchdown", yaw ? 2 : 3);
      const YAML::Node tn = r.node("bounds." + name + ".tuck");
      if (!tn || !tn.IsSequence() || tn.size() != 2) {
        r.fail("bounds." + name + ".tuck", "must be a [lower, upper] pair");
      } else {
        b.tuck = {tn[0].as<double>(0.0), tn[1].as<double>(1.0)};
        if (!(b.tuck[0] <= b.tuck[1])) r.fail("bounds." + name + ".tuck", "lower must not exceed upper");
      }
      if (b.tuck[0] < 0.0 || b.tuck[1] > 1.0) r.fail("bounds." + name + ".tuck", "must lie in [0, 1]");
      if (!yaw) {
        const YAML::Node sn = r.node("bounds." + name + ".shape");
        if (!sn || !sn.IsSequence() || sn.size() != 2) {
          r.fail("bounds." + name + ".shape", "must be a [lower, upper] pair");
        } else {
          b.shape = {sn[0].as<double>(0.0), sn[1].as<double>(0.0)};
          if (!(b.shape[0] <= b.shape[1])) r.fail("bounds." + name + ".shape", "lower must not exceed upper");
        }
      }
      if (!yaw) {
        const YAML::Node sn = r.node("bounds." + name + ".shape_rotation");
        if (!sn || !sn.IsSequence() || sn.size() != 2) {
          r.fail("bounds." + name + ".shape_rotation", "must be a [lower, upper] pair");
        } else {
          b.shape_rotation = {sn[0].as<double>(0.0), sn[1].as<double>(0.0)};
          if (!(b.shape_rotation[0] <= b.shape_rotation[1]))
            r.fail("bounds." + name + ".shape_rotation", "lower must not exceed upper");
        }
      }
      cfg->bounds[name] = b;
    }
  }

  // Obstacle tasks' bounds classes (family class -> obstacle class), and those of jumps over obstacles.
  for (const char* key : {"obstacle_swing.bounds", "obstacle_swing.over.bounds"}) {
    const bool over = std::string(key) == "obstacle_swing.over.bounds";
    if (over && !cfg->over_enabled) continue;
    const YAML::Node ob = r.node(key);
    if (ob && !ob.IsMap()) {
      r.fail(key, "must map a bounds class to another");
    } else if (ob) {
      for (const auto& kv : ob) {
        const std::string from = kv.first.as<std::string>(), to = kv.second.as<std::string>("");
        if (!cfg->bounds.count(from) || !cfg->bounds.count(to)) {
          r.fail(std::string(key) + "." + from, "must map an entry of 'bounds' to another");
        } else if (cfg->bounds.at(from).s1.size() != cfg->bounds.at(to).s1.size()) {
          r.fail(std::string(key) + "." + from, "both classes need the same layout");
        } else {
          (over ? cfg->over_bounds : cfg->obstacle_bounds)[from] = to;
        }
      }
    }
  }

  // Families.
  for (int f = 0; f < kNumFamilies; ++f) {
    const JumpFamily fam = static_cast<JumpFamily>(f);
    const std::string key = std::string("families.") + familyName(fam);
    FamilyConfig fc;
    const std::string push = r.text(key + ".push_last");
    const bool frontal = isFrontal(fam);
    if (fam == JumpFamily::kYawSpin) {
      if (push != "all") r.fail(key + ".push_last", "yaw_spin pushes with all feet: 'all'");
      fc.push_last = PushPair::kAll;
    } else if (push == (frontal ? "right" : "front")) {
      fc.push_last = PushPair::kLeg0;
    } else if (push == (frontal ? "left" : "rear")) {
      fc.push_last = PushPair::kLeg3;
    } else {
      r.fail(key + ".push_last", frontal ? "must be 'left' or 'right'" : "must be 'front' or 'rear'");
    }
    fc.bounds_name = r.text(key + ".bounds");
    if (!fc.bounds_name.empty() && !cfg->bounds.count(fc.bounds_name))
      r.fail(key + ".bounds", "names no entry of 'bounds'");
    else if (cfg->bounds.count(fc.bounds_name) &&
             (fam == JumpFamily::kYawSpin) != (cfg->bounds.at(fc.bounds_name).s1.size() == 4))
      r.fail(key + ".bounds", "yaw_spin needs the yaw bounds layout, the others the planar one");
    cfg->families[f] = fc;
  }

  // Solver defaults.
  cfg->default_solver = r.text("solver.default");
  cfg->budget = static_cast<long>(r.number("solver.budget", 100, 1e9));
  cfg->population = static_cast<int>(r.number("solver.population", 0, 100000));
  cfg->stagnation = static_cast<long>(r.number("solver.stagnation", 0, 1e9));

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
