// Rollout of a decoded plan: body motion, per-foot GRFs, joint angles (IK) and speeds (Jacobian), feed-
// forward torques tau = J^T (-R^T f) per physical leg (a planar leg stands for a pair: each physical leg
// carries half the pair's force), and the flight swing.
#include <algorithm>
#include <cmath>

#include "formulation/jump_model.h"

namespace jump::planner {
namespace {

// Partner of a representative leg: sagittal FR<->FL, RL<->RR (ab/ad mirrored); frontal FR<->RR, RL<->FL.
int partnerOf(const TaskSetup& s, int leg) {
  if (s.kind == ModelKind::kSagittal) return leg == kFR ? kFL : kRR;
  return leg == kFR ? kRR : kFL;
}

void copyToPartner(const TaskSetup& s, int leg, Sample* o) {
  const int p = partnerOf(s, leg);
  const double m = s.kind == ModelKind::kSagittal ? -1.0 : 1.0;  // ab/ad mirror across the body's side
  o->q[p] = Vec3(m * o->q[leg][0], o->q[leg][1], o->q[leg][2]);
  o->qd[p] = Vec3(m * o->qd[leg][0], o->qd[leg][1], o->qd[leg][2]);
  const double k = s.pair_share[p] / s.pair_share[leg];  // forces and torques scale with the share
  o->tau[p] = k * Vec3(m * o->tau[leg][0], o->tau[leg][1], o->tau[leg][2]);
  o->force_W[p] = k * o->force_W[leg];
  o->contact[p] = o->contact[leg];
}

Vec3 omegaOf(const TaskSetup& s, const PlanarState& b) { return b.dtheta * s.normal_W; }
Vec3 velocityOf(const TaskSetup& s, const PlanarState& b) { return b.du * s.axis_u_W + Vec3(0, 0, b.dz); }

}  // namespace

Vec3 bodyPosition(const TaskSetup& s, const PlanarState& b) { return b.u * s.axis_u_W + Vec3(0, 0, b.z); }

namespace {
// m^-1 v with Eigen's 3x3 inverse (cofactors, one reciprocal of the determinant) and product, the same operations
// in the same order, without the inverse's temporary in memory: result(i, j) = cofactor(j, i) / det; Eigen sums
// rows 0 and 1 of the product as a packet, (a0 + a1) + a2, and row 2 as a scalar reduction, a0 + (a1 + a2).
Vec3 inverseTimes(const Mat3& m, const Vec3& v) {
  const double c00 = m(1, 1) * m(2, 2) - m(1, 2) * m(2, 1), c10 = m(2, 1) * m(0, 2) - m(2, 2) * m(0, 1),
               c20 = m(0, 1) * m(1, 2) - m(0, 2) * m(1, 1);
  const double invdet = 1.0 / ((c00 * m(0, 0) + c10 * m(1, 0)) + c20 * m(2, 0));
  const double r00 = c00 * invdet, r01 = c10 * invdet, r02 = c20 * invdet;
  const double r10 = (m(1, 2) * m(2, 0) - m(1, 0) * m(2, 2)) * invdet, r11 = (m(2, 2) * m(0, 0) - m(2, 0) * m(0, 2)) * invdet,
               r12 = (m(0, 2) * m(1, 0) - m(0, 0) * m(1, 2)) * invdet;
  const double r20 = (m(1, 0) * m(2, 1) - m(1, 1) * m(2, 0)) * invdet, r21 = (m(2, 0) * m(0, 1) - m(2, 1) * m(0, 0)) * invdet,
               r22 = (m(0, 0) * m(1, 1) - m(0, 1) * m(1, 0)) * invdet;
  return Vec3((r00 * v[0] + r01 * v[1]) + r02 * v[2], (r10 * v[0] + r11 * v[1]) + r12 * v[2],
              r20 * v[0] + (r21 * v[1] + r22 * v[2]));
}

bool stanceLegR(const TaskSetup& s, const PlanarState& body, const Mat3& R, int leg, Vec3* q, Vec3* qd,
                LegPoints* pts, double* excess) {
  const Vec3 rel_W = s.foot_W[leg] - bodyPosition(s, body);
  const Vec3 foot_B = R.transpose() * rel_W;
  if (!s.geom.inverse(leg, foot_B, q, pts, excess)) {
    *q = s.robot.standJointAngles(leg);
    *qd = Vec3::Zero();
    *pts = s.stand_points[leg];
    return false;
  }
  // The foot is fixed in W: d/dt foot_B = -R^T (omega x (p - c) + c').
  const Vec3 vfoot_B = -(R.transpose() * (omegaOf(s, body).cross(rel_W) + velocityOf(s, body)));
  *qd = inverseTimes(pts->J, vfoot_B);
  pts->foot_vel = vfoot_B;
  return true;
}

// Joints of a stance leg carrying o->force_W[leg]: angles and speeds (IK, Jacobian), reach, torque.
void stanceJoints(const TaskSetup& s, const Mat3& R, int leg, Sample* o) {
  double excess = 0;
  if (!stanceLegR(s, o->body, R, leg, &o->q[leg], &o->qd[leg], &o->pts[leg], &excess))
    o->reach_excess = std::max(o->reach_excess, excess);
  // Length of the leg below its hip along the leg's own downward axis, L1 cos q1 + L2 cos(q1 + q2) = J(0, 1).
  // Near zero (foot near the hip's x axis, leg along the body) ab/ad no longer moves the foot and its angle
  // swings wildly: the validity group keeps it above a minimum.
  o->min_leg_drop = std::min(o->min_leg_drop, o->pts[leg].J(0, 1));
  o->tau[leg] = o->pts[leg].J.transpose() * (-(R.transpose() * o->force_W[leg]));
}
}  // namespace

bool stanceLeg(const TaskSetup& s, const PlanarState& body, int leg, Vec3* q, Vec3* qd, LegPoints* pts,
               double* excess) {
  return stanceLegR(s, body, s.rotation(body.theta), leg, q, qd, pts, excess);
}

bool stanceLeg(const TaskSetup& s, const PlanarState& body, const Mat3& R, int leg, Vec3* q, Vec3* qd,
               LegPoints* pts, double* excess) {
  return stanceLegR(s, body, R, leg, q, qd, pts, excess);
}

std::vector<double> sampleTimes(const DecodedPlan& p, double stance_dt, double flight_dt) {
  std::vector<double> t;
  sampleTimes(p, stance_dt, flight_dt, &t);
  return t;
}

void sampleTimes(const DecodedPlan& p, double stance_dt, double flight_dt, std::vector<double>* out) {
  std::vector<double>& t = *out;
  t.clear();
  auto phase = [&](double t0, double d, double dt, bool include_start) {
    const int n = std::max(1, static_cast<int>(std::ceil(d / dt - 1e-9)));
    for (int k = include_start ? 0 : 1; k <= n; ++k) t.push_back(t0 + d * k / n);
  };
  // Forces ramp to zero at the end of each stance phase: sample the last few ms as well, where a coarse
  // grid would miss the friction ratio of the vanishing force.
  auto tail = [&](double t_end) {
    for (double back : {0.003, 0.001})
      if (back < 0.5 * stance_dt) t.push_back(t_end - back);
  };
  phase(0.0, p.d1, stance_dt, true);
  tail(p.T1);
  phase(p.T1, p.d2, stance_dt, false);
  tail(p.T2);
  phase(p.T2, p.d3, flight_dt, false);
  // Sorted by insertion: only the tails are out of place, a few steps each (a sort's result is unique here: the
  // times are finite and none is -0).
  for (size_t i = 1; i < t.size(); ++i)
    for (size_t j = i; j > 0 && t[j] < t[j - 1]; --j) std::swap(t[j], t[j - 1]);
}

namespace {

// A net planar force below this (N) has no friction ratio to share between the phase-1 feet.
constexpr double kMinNetForce = 1e-9;
// The last sample counts as touchdown when within this of T3 (s).
constexpr double kTouchdownTimeTol = 1e-12;

// Reset what every branch does not overwrite (a full Sample() costs more than the physics).
void resetSample(const DecodedPlan& p, double t, Sample* o) {
  o->t = t;
  o->contact.fill(0);
  for (int leg = 0; leg < kNumLegs; ++leg) {
    o->force_W[leg].setZero();
    o->tau[leg].setZero();
  }
  o->reach_excess = 0;
  o->min_leg_drop = 1.0;
  o->force_rate = 0;
  const bool ph1 = t <= p.T1, ph2 = !ph1 && t <= p.T2;
  o->phase = ph1 ? JumpPhase::kFourFeet : ph2 ? JumpPhase::kTwoFeet : JumpPhase::kFlight;
}

// The stance phases' net wrench (Fu, Fz, M) of a planar model shared over its stance feet: in phase 1 an equal
// friction ratio at both feet and the vertical split balancing the moment (both feet at the same height); the
// lifting pair swings in phase 2.
void planarStance(const TaskSetup& s, const DecodedPlan& p, double t, bool ph1, double Fu, double Fz, double M,
                  const Vec3& c, const Mat3& R, Sample* o) {
  std::array<double, kNumLegs> fz{}, fu{};
  if (ph1) {
    const int a = s.push_leg, b = s.lift_leg;
    const double ra = (s.foot_W[a] - c).dot(s.axis_u_W), rb = (s.foot_W[b] - c).dot(s.axis_u_W);
    const double rz = s.foot_W[a].z() - c.z();
    const double S = rz * Fu - s.kappa * M;
    fz[a] = (S - rb * Fz) / (ra - rb);
    fz[b] = Fz - fz[a];
    const double ratio = std::abs(Fz) > kMinNetForce ? Fu / Fz : 0.0;
    fu[a] = std::abs(Fz) > kMinNetForce ? ratio * fz[a] : 0.5 * Fu;
    fu[b] = Fu - fu[a];
  } else {
    fz[s.push_leg] = Fz;
    fu[s.push_leg] = Fu;
  }
  for (int leg : {kFR, kRL}) {
    const bool stance = ph1 || leg == s.push_leg;
    if (stance) {
      o->contact[leg] = 1;
      o->force_W[leg] = s.pair_share[leg] * (fu[leg] * s.axis_u_W + Vec3(0, 0, fz[leg]));
      stanceJoints(s, R, leg, o);
    } else {
      const SwingSegment seg = p.swing[leg].eval(t, &o->q[leg], &o->qd[leg]);
      const RestPostures& r = p.rest;
      if (seg == SwingSegment::kTucked && r.has_tucked && o->q[leg] == r.q_tucked[leg])
        o->pts[leg] = r.tucked[leg];
      else if (seg == SwingSegment::kLanded && r.has_landed && o->q[leg] == r.q_landed[leg])
        o->pts[leg] = r.landed[leg];
      else
        s.geom.compute(leg, o->q[leg], &o->pts[leg], &o->qd[leg]);
    }
    copyToPartner(s, leg, o);
  }
}

// Yaw spin: four feet, vertical split balancing pitch, equal tangential forces for the yaw torque.
void yawStance(const TaskSetup& s, double Fz, double M, const Vec3& c, const Mat3& R, Sample* o) {
  const double xf = s.foot_W[kFR].x() - c.x(), xr = s.foot_W[kRL].x() - c.x();
  // Tangential magnitudes: front a, rear b with zero net horizontal force (a xf / rho_f = b |xr| /
  // rho_r) and yaw moment 2 a rho_f + 2 b rho_r = M; within 3 % of equal ("all four GRFs equal").
  const double rf = (s.foot_W[kFR] - c).head<2>().norm(), rr = (s.foot_W[kRL] - c).head<2>().norm();
  const double b_over_a = (xf / rf) / (-xr / rr);
  const double fa = M / (2 * rf + 2 * rr * b_over_a), fb = b_over_a * fa;
  for (int leg = 0; leg < kNumLegs; ++leg) {
    const Vec3 r = s.foot_W[leg] - c;
    const double rho = r.head<2>().norm();
    const double fzl = frontSign(leg) > 0 ? -xr * Fz / (2 * (xf - xr)) : xf * Fz / (2 * (xf - xr));
    o->contact[leg] = 1;
    const double ft = frontSign(leg) > 0 ? fa : fb;
    o->force_W[leg] = Vec3(-r.y() / rho * ft, r.x() / rho * ft, fzl);
    stanceJoints(s, R, leg, o);
  }
}

// A stance sample (phase 1 or 2): the body on the phase's polynomials, the GRFs of its wrench, the stance joints.
void stanceSample(const TaskSetup& s, const DecodedPlan& p, double t, Sample* o) {
  const double m = s.mass, g = s.gravity;
  const bool ph1 = t <= p.T1;
  const double tau = ph1 ? t : t - p.T1;
  const AxisMotion& mu = ph1 ? p.p1u : p.p2u;
  const AxisMotion& mz = ph1 ? p.p1z : p.p2z;
  const AxisMotion& mt = ph1 ? p.p1th : p.p2th;
  PlanarState& b = o->body;
  double au, az, ath;
  mu.state(tau, &b.u, &b.du, &au);
  mz.state(tau, &b.z, &b.dz, &az);
  mt.state(tau, &b.theta, &b.dtheta, &ath);
  o->cth = std::cos(b.theta);
  o->sth = std::sin(b.theta);
  const Mat3 R = s.rotation(o->cth, o->sth);
  const double Fu = m * au, Fz = m * (az + g), M = (ph1 ? s.stance_inertia[0] : p.stance_inertia2) * ath;
  const Vec3 c = bodyPosition(s, o->body);
  if (s.planar()) planarStance(s, p, t, ph1, Fu, Fz, M, c, R, o);
  else yawStance(s, Fz, M, c, R, o);
}

// The flight rotation by the trapezoid from T2.
struct FlightRotation {
  double t, theta, rate;
};

// A flight sample: composite-model rotation, legs on their swings; B (body) is set from the ballistic CoM once
// the rotation is final (flightBody).
void flightSample(const TaskSetup& s, const DecodedPlan& p, double t, FlightRotation* fl, Sample* o) {
  const bool planar = s.planar();
  std::array<Vec3, kNumLegs> q{}, qd{};
  double Ic, h;
  flightComposite(s, p, t, &q, &qd, &Ic, &h, &o->pts, &o->com_B, &o->com_vel_B);
  const double rate = (p.flight_L - h) / Ic;
  fl->theta += 0.5 * (rate + fl->rate) * (t - fl->t);
  fl->t = t;
  fl->rate = rate;
  o->body.theta = fl->theta;
  o->body.dtheta = rate;
  for (int leg = 0; leg < kNumLegs; ++leg) {
    if (planar && leg != kFR && leg != kRL) continue;
    o->q[leg] = q[leg];
    o->qd[leg] = qd[leg];
    if (planar) copyToPartner(s, leg, o);
  }
}

// B = c - R o, B' = c' - theta' x R o - R o' (o: the composite CoM from B) on the ballistic CoM.
void flightBody(const TaskSetup& s, const DecodedPlan& p, Sample* o) {
  const double g = s.gravity;
  o->cth = std::cos(o->body.theta);
  o->sth = std::sin(o->body.theta);
  const double tau = o->t - p.T2;
  const Vec2 c(p.com2.x() + p.com_vel2.x() * tau, p.com2.y() + p.com_vel2.y() * tau - 0.5 * g * tau * tau);
  const Vec2 cv(p.com_vel2.x(), p.com_vel2.y() - g * tau);
  const Vec2 b = c - s.toPlane(o->com_B, 0.0, 0.0, o->cth, o->sth);
  const Vec2 bv = cv - s.planeVelocity(o->com_B, o->com_vel_B, o->cth, o->sth, o->body.dtheta);
  o->body.u = b.x();
  o->body.z = b.y();
  o->body.du = bv.x();
  o->body.dz = bv.y();
}

// Force rates of each physical foot between samples.
void forceRates(std::vector<Sample>* out) {
  for (size_t k = 1; k < out->size(); ++k) {
    Sample& o = (*out)[k];
    const Sample& prev = (*out)[k - 1];
    const double dt = o.t - prev.t;
    if (dt <= 0) continue;
    // max_leg |df| / dt = sqrt(max_leg |df|^2) / dt exactly (sqrt and division are monotone): one sqrt.
    double m2 = 0;
    for (int leg = 0; leg < kNumLegs; ++leg) m2 = std::max(m2, (o.force_W[leg] - prev.force_W[leg]).squaredNorm());
    o.force_rate = std::sqrt(m2) / dt;
  }
}

}  // namespace

void rollout(const TaskSetup& s, const DecodedPlan& p, const std::vector<double>& times, std::vector<Sample>* out) {
  out->resize(times.size());
  FlightRotation fl{p.T2, p.s2.theta, p.s2.dtheta};
  size_t first_flight = times.size();
  for (size_t k = 0; k < times.size(); ++k) {
    Sample& o = (*out)[k];
    resetSample(p, times[k], &o);
    if (o.phase != JumpPhase::kFlight) {
      stanceSample(s, p, times[k], &o);
    } else {
      if (first_flight == times.size()) first_flight = k;
      flightSample(s, p, times[k], &fl, &o);
    }
  }
  // Close the flight rotation exactly on the touchdown orientation: the trapezoid's tiny quadrature
  // error against the decoder's Simpson integral is spread linearly over the flight.
  if (first_flight < times.size() && std::abs(times.back() - p.T3) < kTouchdownTimeTol && p.d3 > 0) {
    const double err = p.s3.theta - (*out).back().body.theta;
    for (size_t k = first_flight; k < times.size(); ++k) (*out)[k].body.theta += err * (times[k] - p.T2) / p.d3;
  }
  for (size_t k = first_flight; k < times.size(); ++k) flightBody(s, p, &(*out)[k]);
  forceRates(out);
}

}  // namespace jump::planner
