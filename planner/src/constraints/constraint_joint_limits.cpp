// Groups joint_angle, joint_speed and joint_torque (paper III-C): hardware limits of the robot YAML, the
// speed and torque ones with the configured headroom; j = joint type (ab/ad, hip, knee).
#include <algorithm>
#include <cmath>

#include "constraints/constraints.h"

namespace jump::planner {
namespace {

enum class Limit { kAngle, kSpeed, kTorque };

template <Limit kLimit>
class JointLimit : public Constraint {
 public:
  ConstraintGroup group() const override {
    return kLimit == Limit::kAngle ? ConstraintGroup::kJointAngle
           : kLimit == Limit::kSpeed ? ConstraintGroup::kJointSpeed
                                     : ConstraintGroup::kJointTorque;
  }
  void evaluate(const ConstraintContext& c, GroupViolations* v) const override {
    const RobotModel& r = c.setup.robot;
    const PlannerConfig& cfg = *c.setup.config;
    // Limits per joint type, computed once (the same expressions as per sample).
    double lo[kJointsPerLeg], hi[kJointsPerLeg], scale[kJointsPerLeg] = {1.0, 1.0, 1.0};
    for (int j = 0; j < kJointsPerLeg; ++j) {
      const double shrink = c.tighten;  // rad: 0.03 on the coarse grid
      lo[j] = r.q_min[j] + shrink;
      hi[j] = r.q_max[j] - shrink;
      if (kLimit == Limit::kSpeed) {
        hi[j] = (1.0 - c.tighten) * cfg.speed_fraction * r.qd_max[j];
        scale[j] = r.qd_max[j];
      } else if (kLimit == Limit::kTorque) {
        hi[j] = (1.0 - c.tighten) * cfg.torque_fraction * r.tau_max[j];
        scale[j] = r.tau_max[j];
      }
    }
    // The sums in registers (added to in the same order as into *v).
    double sum[kJointsPerLeg] = {(*v)[0], (*v)[1], (*v)[2]};
    for (const Sample& s : c.samples)
      for (int leg = 0; leg < kNumLegs; ++leg) {
        const Vec3& x = kLimit == Limit::kAngle ? s.q[leg] : kLimit == Limit::kSpeed ? s.qd[leg] : s.tau[leg];
        for (int j = 0; j < kJointsPerLeg; ++j) {
          if (kLimit == Limit::kAngle) {
            // ab/ad limits are given for a left leg; a right leg mirrors them.
            const double q = j == kAbad ? sideSign(leg) * x[j] : x[j];
            sum[j] += std::max(std::max(0.0, q - hi[j]), lo[j] - q);
          } else {
            // max(0, excess) / scale, added only when positive (adding +0 leaves the sum as it is).
            const double excess = std::abs(x[j]) - hi[j];
            if (excess > 0.0) sum[j] += excess / scale[j];
          }
        }
      }
    for (int j = 0; j < kJointsPerLeg; ++j) (*v)[j] = sum[j];
  }
};

}  // namespace

std::unique_ptr<Constraint> makeJointAngleConstraint() { return std::make_unique<JointLimit<Limit::kAngle>>(); }
std::unique_ptr<Constraint> makeJointSpeedConstraint() { return std::make_unique<JointLimit<Limit::kSpeed>>(); }
std::unique_ptr<Constraint> makeJointTorqueConstraint() { return std::make_unique<JointLimit<Limit::kTorque>>(); }

}  // namespace jump::planner
