#include "jump/jump_task.h"

#include <cmath>
#include <sstream>

namespace jump {
namespace {
constexpr const char* kFamilyNames[kNumFamilies] = {"front_jump", "rear_jump",  "left_jump",
                                                    "right_jump", "yaw_spin",   "front_flip",
                                                    "back_flip",  "left_flip",  "right_flip"};
}  // namespace

const char* familyName(JumpFamily f) { return kFamilyNames[static_cast<int>(f)]; }

std::optional<JumpFamily> familyFromName(const std::string& name) {
  for (int i = 0; i < kNumFamilies; ++i)
    if (name == kFamilyNames[i]) return static_cast<JumpFamily>(i);
  return std::nullopt;
}

bool isFrontal(JumpFamily f) {
  return f == JumpFamily::kLeftJump || f == JumpFamily::kRightJump || f == JumpFamily::kLeftFlip ||
         f == JumpFamily::kRightFlip;
}

bool isFlip(JumpFamily f) {
  return f == JumpFamily::kFrontFlip || f == JumpFamily::kBackFlip || f == JumpFamily::kLeftFlip ||
         f == JumpFamily::kRightFlip;
}

double defaultRotation(JumpFamily f) {
  switch (f) {
    case JumpFamily::kBackFlip: return -2 * M_PI;
    case JumpFamily::kFrontFlip: return 2 * M_PI;
    case JumpFamily::kLeftFlip: return -2 * M_PI;
    case JumpFamily::kRightFlip: return 2 * M_PI;
    case JumpFamily::kYawSpin: return M_PI;
    default: return 0.0;
  }
}

double defaultDistance(JumpFamily f) {
  switch (f) {
    case JumpFamily::kFrontJump: return 0.4;
    case JumpFamily::kRearJump: return -0.3;
    case JumpFamily::kLeftJump: return 0.3;
    case JumpFamily::kRightJump: return -0.3;
    case JumpFamily::kLeftFlip: return 0.3;
    case JumpFamily::kRightFlip: return -0.3;
    default: return 0.0;
  }
}

Vec3 JumpTask::targetPosition(const RobotModel& model) const {
  const double z = model.standHeight() + landing_height;
  if (family == JumpFamily::kYawSpin) return Vec3(0, 0, z);
  if (isFrontal(family)) return Vec3(0, distance, z);
  return Vec3(distance, 0, z);
}

Vec3 JumpTask::targetRpy() const {
  if (family == JumpFamily::kYawSpin) return Vec3(0, 0, rotation);
  if (isFrontal(family)) return Vec3(rotation, 0, 0);
  return Vec3(0, rotation, 0);
}

bool JumpTask::addObstacle(const Obstacle& o) {
  if (num_obstacles >= kMaxObstacles) return false;
  obstacles[num_obstacles++] = o;
  return true;
}

std::string validateTask(const JumpTask& t) {
  std::ostringstream os;
  auto finite = [](double v) { return std::isfinite(v); };
  if (static_cast<int>(t.family) < 0 || static_cast<int>(t.family) >= kNumFamilies) return "unknown family";
  if (!finite(t.distance) || !finite(t.rotation) || !finite(t.landing_height) || !finite(t.landing_surface_start))
    return "task values must be finite";
  if (std::abs(t.distance) > 3.0) return "distance must be within +-3 m";
  if (std::abs(t.rotation) > 4 * M_PI) return "rotation must be within +-4 pi rad";
  if (t.landing_height < 0.0 || t.landing_height > 1.0) return "landing height must be in [0, 1] m";
  if (t.num_obstacles < 0 || t.num_obstacles > kMaxObstacles)
    return "at most " + std::to_string(kMaxObstacles) + " obstacles";
  switch (t.family) {
    case JumpFamily::kFrontJump:
      if (t.distance <= 0) return "front_jump needs a positive distance (x forward)";
      break;
    case JumpFamily::kRearJump:
      if (t.distance >= 0) return "rear_jump needs a negative distance (x forward)";
      break;
    case JumpFamily::kLeftJump:
      if (t.distance <= 0) return "left_jump needs a positive distance (y left)";
      break;
    case JumpFamily::kRightJump:
      if (t.distance >= 0) return "right_jump needs a negative distance (y left)";
      break;
    case JumpFamily::kYawSpin:
      if (t.distance != 0) return "yaw_spin lands in place: distance must be 0";
      if (t.rotation == 0) return "yaw_spin needs a non-zero rotation";
      if (t.num_obstacles > 0) return "yaw_spin takes no obstacles";
      break;
    case JumpFamily::kFrontFlip:
      if (t.rotation <= 0) return "front_flip needs a positive pitch rotation";
      break;
    case JumpFamily::kBackFlip:
      if (t.rotation >= 0) return "back_flip needs a negative pitch rotation";
      break;
    case JumpFamily::kLeftFlip:
      if (t.rotation >= 0) return "left_flip needs a negative roll rotation";
      break;
    case JumpFamily::kRightFlip:
      if (t.rotation <= 0) return "right_flip needs a positive roll rotation";
      break;
  }
  if (!isFlip(t.family) && t.family != JumpFamily::kYawSpin && t.rotation != 0)
    return std::string(familyName(t.family)) + " takes no rotation";
  for (int i = 0; i < t.num_obstacles; ++i) {
    const Obstacle& o = t.obstacles[i];
    if (!finite(o.start) || !finite(o.end) || !finite(o.height))
      return "obstacle " + std::to_string(i) + ": values must be finite";
    if (o.end <= o.start) return "obstacle " + std::to_string(i) + ": end must be beyond start";
    if (o.height <= 0 || o.height > 1.5) return "obstacle " + std::to_string(i) + ": height must be in (0, 1.5] m";
  }
  return "";
}

JumpTask defaultTask(JumpFamily family) {
  JumpTask t;
  t.family = family;
  t.distance = defaultDistance(family);
  t.rotation = defaultRotation(family);
  return t;
}

std::string describeTask(const JumpTask& t) {
  std::ostringstream os;
  os << familyName(t.family) << " distance " << t.distance << " m, rotation " << t.rotation << " rad";
  if (t.landing_height > 0) os << ", landing height " << t.landing_height << " m from " << t.landing_surface_start;
  for (int i = 0; i < t.num_obstacles; ++i) {
    const Obstacle& o = t.obstacles[i];
    os << ", " << (o.kind == Obstacle::Kind::kGround ? "ground" : "aerial") << " obstacle [" << o.start << ", "
       << o.end << "] at " << o.height << " m";
  }
  return os.str();
}

}  // namespace jump
