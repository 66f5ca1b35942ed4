#pragma once
// A planned jump as frames at a fixed rate (200 Hz by default), and its binary file format
// (docs/file-formats.md). Frames are the controller's reference: it interpolates them to its own rate.
#include <cstdint>
#include <string>
#include <vector>

#include "jump/types.h"

namespace jump {

enum class JumpPhase : uint8_t {
  kFourFeet = 0,  // [0, T1]: all feet push (paper phase 1)
  kTwoFeet = 1,   // [T1, T2]: the last pushing pair (paper phase 2)
  kFlight = 2,    // [T2, T3]: ballistic
  kLanding = 3,   // after T3: handled by the controller's landing law
};
const char* phaseName(JumpPhase p);

struct TrajectoryFrame {
  double t = 0;                               // s since the start of the jump
  JumpPhase phase = JumpPhase::kFourFeet;
  std::array<uint8_t, kNumLegs> contact{};    // 1 = foot planned on the ground
  Vec3 body_pos_W = Vec3::Zero();             // CoM position, world
  Vec3 body_rpy = Vec3::Zero();               // roll, pitch, yaw (ZYX), continuous (flips reach +-2pi)
  Vec3 body_vel_W = Vec3::Zero();             // CoM velocity, world
  Vec3 body_omega_W = Vec3::Zero();           // angular velocity, world
  JointVector q{};                            // rad, leg*3 + joint
  JointVector qd{};                           // rad/s
  JointVector tau_ff{};                       // Nm, feed-forward joint torque (Eq. 14)
  // N, ground reaction force on each foot, world. Zeroed explicitly: Eigen's default constructor leaves a Vec3
  // uninitialised, so `{}` alone would not.
  std::array<Vec3, kNumLegs> foot_force_W = {Vec3::Zero(), Vec3::Zero(), Vec3::Zero(), Vec3::Zero()};
};

// Metadata travelling with the frames in the file header.
struct TrajectoryInfo {
  double frame_rate_hz = 200.0;
  double takeoff_time = 0;     // s, T2 (last foot leaves the ground)
  double touchdown_time = 0;   // s, T3 (planned touchdown)
};

struct Trajectory {
  TrajectoryInfo info;
  std::vector<TrajectoryFrame> frames;

  double duration() const { return frames.empty() ? 0.0 : frames.back().t - frames.front().t; }
  // Reference at time t, linearly interpolated between frames (clamped at the ends); phase and contacts
  // are those of the frame at or before t.
  TrajectoryFrame sample(double t) const;
  // Allocation-free variant for the control loop.
  void sample(double t, TrajectoryFrame* out) const;
};

// Binary format, version 1 (little endian):
//   magic "QJTRAJ01" (8 bytes) | uint32 version | uint32 header_bytes | float64 frame_rate_hz |
//   float64 takeoff_time | float64 touchdown_time | uint32 frame_count | uint32 column_count |
//   uint32 layout_bytes | char layout[layout_bytes] (comma-separated column names) |
//   uint32 crc32 (of every byte of header and payload, with this field as zero) |
//   payload: frame_count * column_count float64, row-major.
constexpr uint32_t kTrajectoryFormatVersion = 1;
// Column names of the version-1 layout, in order.
const std::vector<std::string>& trajectoryColumns();

// Throw TrajectoryFileError naming the problem (path, field, frame).
class TrajectoryFileError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};
// Writes atomically (temporary file + rename): a crash never leaves a half-written file under `path`.
void writeTrajectory(const std::string& path, const Trajectory& traj);
std::vector<uint8_t> encodeTrajectory(const Trajectory& traj);
Trajectory readTrajectory(const std::string& path);
Trajectory decodeTrajectory(const std::vector<uint8_t>& bytes, const std::string& what = "trajectory");

}  // namespace jump
