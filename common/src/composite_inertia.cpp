#include "jump/composite_inertia.h"

#include <vector>

#include "jump/leg_kinematics.h"

namespace jump {
namespace {

struct MassElement {
  double mass;
  Vec3 com_B;
  Mat3 inertia_B;  // about its own centre
};

// Uniform rod between a and b: inertia m L^2 / 12 about axes perpendicular to it.
MassElement rod(double mass, const Vec3& a, const Vec3& b) {
  const Vec3 d = b - a;
  const double L = d.norm();
  const Vec3 u = L > 0 ? Vec3(d / L) : Vec3(Vec3::UnitZ());
  return {mass, 0.5 * (a + b), mass * L * L / 12.0 * (Mat3::Identity() - u * u.transpose())};
}

std::vector<MassElement> legElements(const RobotModel& model, const JointVector& q) {
  const LegKinematics kin(model);
  std::vector<MassElement> out;
  for (int leg = 0; leg < kNumLegs; ++leg) {
    const Vec3 ql(q[leg * 3], q[leg * 3 + 1], q[leg * 3 + 2]);
    const Vec3 hip = kin.hipPitchInBody(leg, ql), knee = kin.kneeInBody(leg, ql), foot = kin.footInBody(leg, ql);
    out.push_back({model.abad_link_mass, hip, Mat3::Zero()});
    out.push_back(rod(model.thigh_mass, hip, knee));
    out.push_back(rod(model.shank_mass, knee, foot));
  }
  return out;
}

// Inertia of the elements about point c (parallel-axis theorem), trunk excluded.
Mat3 legsInertiaAbout(const std::vector<MassElement>& elements, const Vec3& c) {
  Mat3 I = Mat3::Zero();
  for (const auto& e : elements) {
    const Vec3 r = e.com_B - c;
    I += e.inertia_B + e.mass * (r.squaredNorm() * Mat3::Identity() - r * r.transpose());
  }
  return I;
}

Mat3 pointMassAbout(double mass, const Vec3& p, const Vec3& c) {
  const Vec3 r = p - c;
  return mass * (r.squaredNorm() * Mat3::Identity() - r * r.transpose());
}

}  // namespace

Vec3 compositeComOffset(const RobotModel& model, const JointVector& q) {
  Vec3 sum = Vec3::Zero();  // trunk at the origin contributes nothing
  double mass = model.trunk_mass;
  for (const auto& e : legElements(model, q)) {
    sum += e.mass * e.com_B;
    mass += e.mass;
  }
  return sum / mass;
}

Mat3 trunkInertia(const RobotModel& model) {
  const JointVector q = model.standJointVector();
  const Vec3 com = compositeComOffset(model, q);
  const Mat3 rest = legsInertiaAbout(legElements(model, q), com) + pointMassAbout(model.trunk_mass, Vec3::Zero(), com);
  const Vec3 diag = model.body_inertia_B - rest.diagonal();
  if ((diag.array() <= 0).any())
    throw ConfigError("robot config: the legs alone exceed body_inertia; reduce leg masses or raise the inertia");
  return diag.asDiagonal();
}

Mat3 compositeInertia(const RobotModel& model, const JointVector& q) {
  const Vec3 com = compositeComOffset(model, q);
  return trunkInertia(model) + pointMassAbout(model.trunk_mass, Vec3::Zero(), com) +
         legsInertiaAbout(legElements(model, q), com);
}

}  // namespace jump
