#pragma once
// Robot-interface configuration (config/robot_interface/can.yaml), read once and validated: every problem
// is collected and reported in one ConfigError.
#include <array>
#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "jump/types.h"
#include "jump_can/joint_mapping.h"
#include "jump_can/motor_codec.h"

namespace jump {
namespace can {

// One motor on a bus: where it sits, how to speak to it, how its frame maps to the joint.
struct MotorSlot {
  int leg = 0;          // FR FL RR RL
  int joint = 0;        // ab/ad, hip, knee
  int bus = 0;          // index into CanConfig::buses
  uint32_t motor_id = 0;  // CAN id of its commands; the firmware puts it in byte 0 of its reply
  std::string model;      // key of motor_models
  MotorRanges ranges;
  JointMap map;
};

struct CanTiming {
  double control_period_s = 0.001;     // s, the controller tick the budget is computed for
  double reply_deadline_s = 0.0008;    // s after the first command of a tick by which every reply is due
  double special_frame_timeout_s = 0.05;  // s to wait for the answer to an enter/exit/zero frame
  int special_frame_attempts = 3;      // tries per motor
  int missed_ticks_to_fault = 3;       // consecutive ticks without a reply before a motor's link is lost
  bool realtime = false;               // advance() sleeps to the next absolute tick (hardware); else returns
};

// The IMU side channel: not on the motor buses (docs/can-wiring.md "IMU frames").
struct ImuChannel {
  bool enabled = true;
  std::string interface;
  uint32_t base_id = 0x100;       // base+0 quaternion, +1 gyro, +2 accel, +3 body position, +4 body velocity
  int missed_ticks_to_fault = 20; // ticks without a fresh orientation before read() fails
  // true: one sample per tick right after the motor replies (the emulator); the bridge waits for it up to a
  // reply deadline. false: an asynchronous source (an IMU relay); the bridge takes the latest sample, no wait.
  bool synchronous = true;
};

// Plausibility of replies in the joint frame: decoded values beyond these are dropped and counted.
struct ReplyChecks {
  double position_margin_rad = 0.5;  // beyond the robot's joint limits
  double velocity_limit_factor = 2.0;  // times the robot's joint speed limit
};

struct CanConfig {
  int bitrate = 1000000;   // bit/s, for the bus budget
  uint32_t master_id = 0;  // CAN id of motor replies
  std::array<std::string, kNumLegs> bus_interfaces;  // one leg per bus, leg order
  std::map<std::string, MotorRanges> motor_models;
  std::array<MotorSlot, kNumJoints> motors;  // indexed leg * 3 + joint
  CanTiming timing;
  ImuChannel imu;
  ReplyChecks reply_checks;
  bool zero_on_enable = false;  // send set-zero after enter-motor-mode (only in the calibration pose!)
};

// Throws ConfigError listing every problem.
CanConfig loadCanConfig(const std::string& path);
// Joint-frame gain limits a controller commands up to, per joint type [ab/ad, hip, knee] (the controller's
// max_kp / max_kd): one line per motor whose model cannot apply them (the firmware clamps kp and kd to its range
// without telling anyone). Empty: every gain within the limits reaches the motors as sent.
std::vector<std::string> gainLimitProblems(const CanConfig& config, const Vec3& max_kp_joint, const Vec3& max_kd_joint);
// Interfaces renamed by a prefix, e.g. "vcan" turns can0..can4 into vcan0..vcan4 (tests, emulators).
void renameInterfaces(CanConfig* config, const std::string& from_prefix, const std::string& to_prefix);

}  // namespace can
}  // namespace jump
