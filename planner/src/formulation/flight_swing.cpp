// The legs' flight swings (docs/formulation.md, "Flight": lift-off Hermite into the tuck, hold, untuck into the
// landing posture) and the Simpson integral of the trunk's flight rotation over them.
#include <algorithm>
#include <cmath>

#include "formulation/decoder_stages.h"

namespace jump::planner::decoder {
namespace {

// A cubic Hermite from rest peaks at 1.5 |dq| / ramp; 1.6 leaves room for the lift-off speed.
constexpr double kTuckRampSpeedFactor = 1.6;

}  // namespace

PairSwing pairSwing(const TaskSetup& setup, const double* x, int leg, double depth) {
  const PlannerConfig& c = *setup.config;
  PairSwing p;
  p.depth = depth;
  p.q_tuck_full = setup.q_tuck[leg];
  p.lead = c.untuck_lead;
  const DesignLayout& ix = setup.layout;
  if (setup.obstacle_swing) {
    const bool front = frontSign(leg) > 0;
    if (!front) p.depth = x[ix.tuck_rear];
    p.q_tuck_full[1] = front ? x[ix.hip_tuck_front] : x[ix.hip_tuck_rear];
    p.lead = front ? x[ix.lead_front] : x[ix.lead_rear];
    p.hip_as_given = p.ramp_whole_lead = setup.over_obstacle;
  }
  return p;
}

Swing makeSwing(const TaskSetup& setup, double t0, const Vec3& q0, const Vec3& qd0, int leg, const PairSwing& ps,
                double T3) {
  const PlannerConfig& c = *setup.config;
  Swing s;
  s.t0 = t0;
  s.q0 = q0;
  s.qd0 = qd0;
  s.q_land = setup.q_land[leg];
  s.q_tuck = s.q_land + ps.depth * (ps.q_tuck_full - s.q_land);
  double ramp = c.tuck_ramp, lead = ps.lead, uramp = std::min(c.untuck_ramp, ps.lead), knee_ramp = 0;
  if (ps.hip_as_given) {
    // Jump over obstacles: the tuck hip as given; the tuck ramp is long enough for the joint speed limits, and
    // the untuck ramps over its whole lead.
    s.q_tuck[1] = ps.q_tuck_full[1];
    auto need = [&](int j) {
      return kTuckRampSpeedFactor * std::abs(s.q_tuck[j] - q0[j]) / (c.speed_fraction * setup.robot.qd_max[j]);
    };
    knee_ramp = std::max(ramp, need(2));
    // Knee first: the hip swings over a longer ramp, so a lifted foot rises before it travels (a rear foot
    // swinging forward under the trunk, a front foot lifting off before an obstacle's near face).
    ramp = std::max(need(1), c.over_tuck_hip_ramp_factor * knee_ramp);
  }
  if (ps.ramp_whole_lead) uramp = ps.lead;
  const double avail = T3 - t0;
  if (ramp + lead > avail) {
    const double k = avail / (ramp + lead);
    ramp *= k;
    lead *= k;
    uramp *= k;
    knee_ramp *= k;
  }
  s.t_tucked = t0 + ramp;
  if (knee_ramp > 0 && knee_ramp < ramp) s.t_knee_tucked = t0 + knee_ramp;
  s.t_untuck = T3 - lead;
  s.t_landed = s.t_untuck + uramp;
  return s;
}

double simpson(const TaskSetup& setup, const DecodedPlan& plan, double L, double a, double b, int n,
               SwingTermsMemo* memo, double* rate_a, Vec3* com_a, Vec3* com_vel_a) {
  const double fa = flightRate(setup, plan, L, a, memo, com_a, com_vel_a);
  if (rate_a) *rate_a = fa;
  if (b <= a) return 0.0;
  const double h = (b - a) / n;
  double sum = fa + flightRate(setup, plan, L, b, memo);
  for (int i = 1; i < n; ++i) sum += (i % 2 ? 4.0 : 2.0) * flightRate(setup, plan, L, a + i * h, memo);
  return sum * h / 3.0;
}

}  // namespace jump::planner::decoder
