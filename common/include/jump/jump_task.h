#pragma once
// A jumping task: motion family, target landing pose, obstacles, landing surface. Fixed size (no heap) so
// the controller can hold and compare tasks in its loop.
#include <array>
#include <optional>
#include <string>

#include "jump/robot_model.h"

namespace jump {

enum class JumpFamily : int {
  kFrontJump = 0,
  kRearJump,
  kLeftJump,
  kRightJump,
  kYawSpin,
  kFrontFlip,
  kBackFlip,
  kLeftFlip,
  kRightFlip,
};
constexpr int kNumFamilies = 9;

// "front_jump", "rear_jump", ..., "right_flip".
const char* familyName(JumpFamily f);
std::optional<JumpFamily> familyFromName(const std::string& name);
// Sagittal families move along x and rotate about y; frontal ones along y about x; yaw spin about z.
bool isFrontal(JumpFamily f);
bool isFlip(JumpFamily f);
// Default rotation about the family's axis (rad, right-hand rule): back flip -2pi (nose up and over),
// front flip +2pi, left flip -2pi (right side rises, robot rolls to its left), right flip +2pi, yaw spin
// +pi, jumps 0.
double defaultRotation(JumpFamily f);
// Default signed distance along the family's axis (m): front 0.4, rear -0.3, left 0.3, right -0.3, flips
// and spin 0 except left/right flips (+-0.3 toward the roll).
double defaultDistance(JumpFamily f);

struct Obstacle {
  enum class Kind : int { kGround = 0, kAerial = 1 };
  Kind kind = Kind::kGround;
  // Extent along the family's axis (x for sagittal, y for frontal), world frame, start < end.
  double start = 0, end = 0;  // m
  // Ground: occupies z in [0, height]. Aerial: occupies z >= height (its lower edge). Both with the same
  // extent = a window.
  double height = 0;  // m
};

constexpr int kMaxObstacles = 4;

struct JumpTask {
  JumpFamily family = JumpFamily::kFrontJump;
  double distance = 0;        // m, signed landing displacement along the family's axis (x or y)
  double rotation = 0;        // rad, about the family's axis (pitch, roll or yaw)
  double landing_height = 0;  // m, height of the landing surface (a desk) above the take-off ground
  double landing_surface_start = 0;  // m along the axis where the raised surface begins (if height > 0)
  int num_obstacles = 0;
  std::array<Obstacle, kMaxObstacles> obstacles{};

  // Target CoM landing position in W (origin = CoM at the start, on the ground plane's vertical).
  Vec3 targetPosition(const RobotModel& model) const;
  // Target body roll, pitch, yaw (rad, continuous: a back flip ends at pitch -2pi).
  Vec3 targetRpy() const;
  bool addObstacle(const Obstacle& o);
};

// Validates a task against the family's sign conventions and physical ranges; returns an empty string when
// valid, else the reason.
std::string validateTask(const JumpTask& task);
// A task with the family's defaults.
JumpTask defaultTask(JumpFamily family);
std::string describeTask(const JumpTask& task);

}  // namespace jump
