// Groups joint_angle, joint_speed and joint_torque (paper III-C): hardware limits of the robot YAML, the
// speed and torque ones with the configured headroom; j = joint type (ab/ad, hip, knee).
#include <algorithm>
#include <cmath>

#include "constraints.h"

namespace jump::planner {
namespace {

enum class Limit { kAngle, kSpeed, kTorque };

class JointLimit : public Constraint {
 public:
  explicit JointLimit(Limit l) : limit_(l) {}
  ConstraintGroup group() const override {
    return limit_ == Limit::kAngle ? ConstraintGroup::kJointAngle
           : limit_ == Limit::kSpeed ? ConstraintGroup::kJointSpeed
                                     : ConstraintGroup::kJointTorque;
  }
  void evaluate(const ConstraintContext& c, GroupViolations* v) const override {
    const RobotModel& r = c.setup.robot;
    const PlannerConfig& cfg = *c.setup.config;
    for (const Sample& s : c.samples)
      for (int leg = 0; leg < kNumLegs; ++leg) {
        for (int j = 0; j < kJointsPerLeg; ++j) {
          double viol = 0;
          switch (limit_) {
            case Limit::kAngle: {
              // ab/ad limits are given for a left leg; a right leg mirrors them.
              const double q = j == kAbad ? sideSign(leg) * s.q[leg][j] : s.q[leg][j];
              const double shrink = c.tighten;  // rad: 0.03 on the coarse grid
              viol = std::max({0.0, q - (r.q_max[j] - shrink), (r.q_min[j] + shrink) - q});
              break;
            }
            case Limit::kSpeed:
              viol = std::max(0.0, std::abs(s.qd[leg][j]) - (1.0 - c.tighten) * cfg.speed_fraction * r.qd_max[j]) / r.qd_max[j];
              break;
            case Limit::kTorque:
              viol = std::max(0.0, std::abs(s.tau[leg][j]) - (1.0 - c.tighten) * cfg.torque_fraction * r.tau_max[j]) / r.tau_max[j];
              break;
          }
          (*v)[j] += viol;
        }
      }
  }

 private:
  Limit limit_;
};

}  // namespace

std::unique_ptr<Constraint> makeJointAngleConstraint() { return std::make_unique<JointLimit>(Limit::kAngle); }
std::unique_ptr<Constraint> makeJointSpeedConstraint() { return std::make_unique<JointLimit>(Limit::kSpeed); }
std::unique_ptr<Constraint> makeJointTorqueConstraint() { return std::make_unique<JointLimit>(Limit::kTorque); }

}  // namespace jump::planner
