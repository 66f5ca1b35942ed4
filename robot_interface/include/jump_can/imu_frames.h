#pragma once
// The IMU side channel (docs/can-wiring.md "IMU frames"). The Mini Cheetah's IMU is not on the motor buses;
// on the emulated robot the emulator process publishes the plant's body state as five small frames on a
// CAN interface of its own, right after the last motor reply of a tick (state at the same instant as the
// replies). Every value is a big-endian int16 with a fixed scale:
//   base+0 orientation body->world quaternion w x y z, scale 1/32767
//   base+1 gyro in B  x y z (rad/s, scale 1/1000), then a uint16 sequence number
//   base+2 accelerometer (specific force) in B x y z (m/s^2, scale 1/500), then the sequence number
//   base+3 body (CoM) position in W x y z (m, scale 1/10000), then the sequence number   (emulator only)
//   base+4 body (CoM) velocity in W x y z (m/s, scale 1/1000), then the sequence number  (emulator only)
// Frames 3 and 4 stand in for motion capture; a real robot would not send them.
#include <array>
#include <cstdint>

#include "jump/types.h"

namespace jump {
namespace can {

struct ImuSample {
  Quat orientation = Quat::Identity();  // body -> world
  Vec3 gyro_B = Vec3::Zero();           // rad/s
  Vec3 accel_B = Vec3::Zero();          // m/s^2
  bool has_body_position = false;
  Vec3 pos_W = Vec3::Zero();  // m
  Vec3 vel_W = Vec3::Zero();  // m/s
  uint16_t sequence = 0;
};

constexpr int kImuFrameCount = 5;
struct ImuFrame {
  uint32_t can_id = 0;
  std::array<uint8_t, 8> data{};
};

std::array<ImuFrame, kImuFrameCount> encodeImu(const ImuSample& sample, uint32_t base_id);

// Accumulates frames of one sample; complete() once a plausible quaternion, gyro and accel of one sequence
// number arrived. A quaternion frame that is not a unit quaternion (e.g. all zero from an IMU whose filter has
// not converged) is refused, so no sample completes and the bridge's IMU timeout faults: never "level".
class ImuAssembler {
 public:
  explicit ImuAssembler(uint32_t base_id) : base_id_(base_id) {}
  // `can_id` as received, flags included. False when the frame is not a data frame of this channel (extended,
  // remote or error frames are not), has the wrong length, or is an implausible quaternion.
  bool add(uint32_t can_id, const uint8_t* data, int length);
  bool complete() const { return have_quat_ && have_gyro_ && have_accel_ && gyro_seq_ == accel_seq_; }
  // The sample assembled so far (orientation normalised). has_body_position only when position and velocity
  // of one sequence number are this sample's or the one before (the bridge takes a sample when its IMU frames
  // are in, before that sample's body frames arrive): a motion-capture dropout clears it within two samples.
  ImuSample sample() const;
  // Starts the next sample; the body frames are kept for it (their sequence number bounds their age).
  void reset() { have_quat_ = have_gyro_ = have_accel_ = false; }
  uint64_t refusedQuaternions() const { return refused_quaternions_; }

 private:
  uint32_t base_id_;
  ImuSample sample_;
  bool have_quat_ = false, have_gyro_ = false, have_accel_ = false, have_pos_ = false, have_vel_ = false;
  uint16_t gyro_seq_ = 0, accel_seq_ = 0, pos_seq_ = 0, vel_seq_ = 0;
  uint64_t refused_quaternions_ = 0;
};

}  // namespace can
}  // namespace jump
