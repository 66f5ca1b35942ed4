#include "jump_sim/jump_judge.h"

#include <cmath>
#include <sstream>

#include "jump/rotation.h"
#include "jump_sim/jump_events.h"

namespace jump::sim {

void comparePlan(const Trajectory& plan, int axis, JumpMetrics* m) {
  m->planned_takeoff_time = plan.info.takeoff_time;
  m->planned_touchdown_time = plan.info.touchdown_time;
  const TrajectoryFrame a = plan.sample(plan.info.takeoff_time);
  m->planned_takeoff_vel_W = a.body_vel_W;
  m->planned_takeoff_pos_W = a.body_pos_W;
  m->planned_touchdown_pos_W = plan.sample(plan.info.touchdown_time).body_pos_W;
  m->planned_takeoff_rate = a.body_omega_W[axis];
  m->planned_touchdown_rotation = plan.sample(plan.info.touchdown_time).body_rpy[axis == 2 ? 2 : axis];
}

void judgeRun(const MujocoPlant& plant, const JumpTask& task, const RunOptions& opt, const PlantState& st,
              int axis, double rotation, const RunEnd& end, JumpMetrics* m) {
  const RobotModel& robot = plant.robot();
  m->rotation = rotation;
  m->final_pos_W = st.base_pos_W;
  m->target_pos_W = task.targetPosition(robot);
  m->landing_position_error_m =
      std::hypot(st.base_pos_W.x() - m->target_pos_W.x(), st.base_pos_W.y() - m->target_pos_W.y());
  // A missing flip ends upright, geodesically near the target: beyond half a turn the continuous rotation
  // decides.
  const Mat3 R_target = rotationFromRpy(task.targetRpy());
  const double geodesic = Eigen::AngleAxisd(R_target.transpose() * st.base_quat.toRotationMatrix()).angle();
  const double target_rotation = task.targetRpy()[axis];
  const double unwrapped = std::abs(rotation - target_rotation);
  m->landing_orientation_error_rad = unwrapped > M_PI ? unwrapped : geodesic;
  const Vec3 up = st.base_quat * Vec3::UnitZ();
  const int feet_down = feetDown(st);
  const double stand_z = robot.standHeight() + task.landing_height + plant.landingSurfaceOffset();
  m->stood_after = end.landed && !end.faulted && feet_down == kNumLegs && up.z() > std::cos(kStandMaxTilt) &&
                   std::abs(st.base_pos_W.z() - stand_z) < kStandHeightTolerance &&
                   st.base_vel_W.norm() < kStandMaxSpeed;
  std::ostringstream why_not;
  if (!end.stop_reason.empty()) why_not << end.stop_reason << "; ";
  if (!m->jumped) why_not << "never left the ground; ";
  if (m->landing_position_error_m > opt.position_tolerance)
    why_not << "landed " << m->landing_position_error_m << " m from the target; ";
  if (m->landing_orientation_error_rad > opt.orientation_tolerance)
    why_not << "orientation off by " << m->landing_orientation_error_rad << " rad (rotation " << rotation << " of "
            << target_rotation << "); ";
  if (m->non_foot_contacts > 0) {
    why_not << "non-foot contacts:";
    for (const auto& g : m->non_foot_contact_geoms) why_not << " " << g;
    why_not << "; ";
  }
  if (!m->stood_after) why_not << "not standing after (feet down " << feet_down << ", up.z " << up.z() << ", z "
                               << st.base_pos_W.z() << " vs " << stand_z << "); ";
  m->failure = why_not.str();
  if (m->failure.size() >= 2) m->failure.resize(m->failure.size() - 2);
  m->success = m->failure.empty();
  m->success_tight = m->success && m->landing_position_error_m <= opt.tight_position_tolerance &&
                     m->landing_orientation_error_rad <= opt.tight_orientation_tolerance;
}

}  // namespace jump::sim
