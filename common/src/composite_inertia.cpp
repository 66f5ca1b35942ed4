#include "jump/composite_inertia.h"

namespace jump {
namespace {

Mat3 pointMassAbout(double mass, const Vec3& p, const Vec3& c) {
  const Vec3 r = p - c;
  return mass * (r.squaredNorm() * Mat3::Identity() - r * r.transpose());
}

using AllLinks = std::array<std::array<LinkMotion, kJointsPerLeg>, kNumLegs>;

// Every leg link of posture q moving at joint speeds qd (nullptr: at rest).
AllLinks legLinks(const RobotModel& model, const JointVector& q, const JointVector* qd, const LegMassModel& mass) {
  const LegKinematics kin(model);
  AllLinks out;
  for (int leg = 0; leg < kNumLegs; ++leg) {
    const Vec3 ql = legJoints(q, leg);
    const Vec3 qdl = qd ? legJoints(*qd, leg) : Vec3::Zero();
    LegPoints p;
    kin.compute(leg, ql, &p, &qdl);
    mass.motions(leg, p, qdl, &out[leg]);
  }
  return out;
}

}  // namespace

LegMassModel::LegMassModel(const RobotModel& model)
    : l0_(model.abad_link_length), l1_(model.thigh_link_length), l2_(model.shank_link_length) {
  for (int leg = 0; leg < kNumLegs; ++leg)
    for (int l = 0; l < kJointsPerLeg; ++l) links_[leg][l] = model.legLink(leg, l);
}

void LegMassModel::motions(int leg, const LegPoints& p, const Vec3& qd,
                           std::array<LinkMotion, kJointsPerLeg>* out) const {
  // Ab/ad frame: x of B; its y axis points from the ab/ad joint to the hip pitch joint (outboard for a left
  // leg: (hip - abad) = s L0 y_a). Thigh and shank keep that y axis and point along their own -z.
  const Vec3 x_a = Vec3::UnitX();
  const Vec3 y_a = (p.hip - p.abad) / (sideSign(leg) * l0_);
  const Vec3 z_t = (p.hip - p.knee) / l1_, z_s = (p.knee - p.foot) / l2_;
  LinkMotion& a = (*out)[kAbadLink];
  LinkMotion& t = (*out)[kThighLink];
  LinkMotion& s = (*out)[kShankLink];
  a.R << x_a, y_a, x_a.cross(y_a);
  t.R << y_a.cross(z_t), y_a, z_t;
  s.R << y_a.cross(z_s), y_a, z_s;
  a.omega = qd[0] * x_a;
  t.omega = a.omega - qd[1] * y_a;
  s.omega = t.omega - qd[2] * y_a;
  const Vec3 origin[kJointsPerLeg] = {p.abad, p.hip, p.knee};
  const Vec3 origin_vel[kJointsPerLeg] = {Vec3::Zero(), p.hip_vel, p.knee_vel};
  for (int l = 0; l < kJointsPerLeg; ++l) {
    LinkMotion& m = (*out)[l];
    const Vec3 arm = m.R * links_[leg][l].com;
    m.com = origin[l] + arm;
    m.com_vel = origin_vel[l] + m.omega.cross(arm);
  }
}

Vec3 compositeComOffset(const RobotModel& model, const JointVector& q) {
  const LegMassModel mass(model);
  const auto links = legLinks(model, q, nullptr, mass);
  Vec3 sum = Vec3::Zero();  // the trunk, centred at B, contributes nothing
  for (int leg = 0; leg < kNumLegs; ++leg)
    for (int l = 0; l < kJointsPerLeg; ++l) sum += mass.link(leg, l).mass * links[leg][l].com;
  return sum / model.mass;
}

Mat3 compositeInertia(const RobotModel& model, const JointVector& q) {
  const LegMassModel mass(model);
  const auto links = legLinks(model, q, nullptr, mass);
  const Vec3 c = compositeComOffset(model, q);
  Mat3 I = Mat3(model.trunk_inertia_B.asDiagonal()) + pointMassAbout(model.trunk_mass, Vec3::Zero(), c);
  for (int leg = 0; leg < kNumLegs; ++leg)
    for (int l = 0; l < kJointsPerLeg; ++l) {
      const LinkInertial& li = mass.link(leg, l);
      const LinkMotion& m = links[leg][l];
      I += m.R * li.inertia * m.R.transpose() + pointMassAbout(li.mass, m.com, c);
    }
  return I;
}

Vec3 compositeInternalMomentum(const RobotModel& model, const JointVector& q, const JointVector& qd) {
  // h = sum over links of (R I R^T w + m r x r') - M c x c' (the trunk at rest at B adds nothing).
  const LegMassModel mass(model);
  const AllLinks links = legLinks(model, q, &qd, mass);
  Vec3 h = Vec3::Zero(), mr = Vec3::Zero(), mv = Vec3::Zero();
  for (int leg = 0; leg < kNumLegs; ++leg)
    for (int l = 0; l < kJointsPerLeg; ++l) {
      const LinkInertial& li = mass.link(leg, l);
      const LinkMotion& m = links[leg][l];
      h += m.R * li.inertia * m.R.transpose() * m.omega + li.mass * m.com.cross(m.com_vel);
      mr += li.mass * m.com;
      mv += li.mass * m.com_vel;
    }
  return h - (mr / model.mass).cross(mv);
}

}  // namespace jump
