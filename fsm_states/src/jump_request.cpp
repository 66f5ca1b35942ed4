#include "jump_fsm/jump_request.h"

#include <algorithm>
#include <cmath>

#include "jump/trajectory_plausibility.h"

namespace jump::fsm {

std::string checkJumpTask(const ControllerConfig& c, const JumpTask& task) {
  const int family = static_cast<int>(task.family);
  if (family < 0 || family >= kNumFamilies) return "unknown family " + std::to_string(family);
  bool finite = std::isfinite(task.distance) && std::isfinite(task.rotation) && std::isfinite(task.landing_height) &&
                std::isfinite(task.landing_surface_start);
  for (int i = 0; i < std::min(std::max(task.num_obstacles, 0), kMaxObstacles); ++i) {
    const Obstacle& o = task.obstacles[i];
    finite = finite && std::isfinite(o.start) && std::isfinite(o.end) && std::isfinite(o.height);
  }
  if (!finite) return "task values must be finite (NaN or infinity received)";
  if (std::abs(task.distance) > c.max_command_distance)
    return "distance " + std::to_string(task.distance) + " m outside +-" + std::to_string(c.max_command_distance) + " m";
  if (std::abs(task.rotation) > c.max_command_rotation)
    return "rotation " + std::to_string(task.rotation) + " rad outside +-" + std::to_string(c.max_command_rotation) +
           " rad";
  if (task.landing_height < 0 || task.landing_height > c.max_landing_height)
    return "landing height outside [0, " + std::to_string(c.max_landing_height) + "] m";
  const std::string invalid = validateTask(task);
  if (!invalid.empty()) return "invalid task: " + invalid;
  return {};
}

std::string selectJumpEntry(const ControllerConfig& c, const RobotModel& model, const TrajectoryLibrary* library,
                            const JumpTask& task, Selection* selection) {
  if (library == nullptr || library->size() == 0) return "no trajectory library loaded";
  SelectorOptions opt;
  opt.tolerance = c.selector_tolerance;
  opt.accuracy_distance_m = c.selector_accuracy_distance;
  opt.accuracy_rotation_rad = c.selector_accuracy_rotation;
  opt.accuracy_height_m = c.selector_accuracy_height;
  opt.accuracy_position_m = c.selector_accuracy_position;
  opt.require_certified = !c.allow_uncertified;
  opt.min_success_rate = c.min_success_rate;
  const Selection sel = library->select(task, opt);
  if (!sel.ok || sel.trajectory == nullptr || sel.entry == nullptr)
    return std::string("no library entry fits: ") + (sel.reason ? sel.reason : "") + " (nearest distance " +
           std::to_string(sel.distance) + ")";
  if (!c.allow_uncertified && !(sel.entry->has_certification && sel.entry->certification.certified))
    return "entry " + sel.entry->id + " is not certified and allow_uncertified is false";
  if (!c.allow_uncertified && sel.entry->certification.success_rate < c.min_success_rate)
    return "entry " + sel.entry->id + " lands in fewer than min_success_rate of its rollouts";
  std::string implausible;
  if (!checkTrajectoryPlausible(*sel.trajectory, model, &implausible))
    return "entry " + sel.entry->id + " implausible for this robot: " + implausible;
  *selection = sel;
  return {};
}

}  // namespace jump::fsm
