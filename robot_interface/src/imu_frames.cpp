#include "jump_can/imu_frames.h"

#include <algorithm>
#include <cmath>

#include <linux/can.h>

namespace jump {
namespace can {
namespace {

void putInt16(double value, double scale, uint8_t* out) {
  const long code = std::clamp(std::lround(value / scale), -32767L, 32767L);
  const uint16_t u = static_cast<uint16_t>(static_cast<int16_t>(code));
  out[0] = static_cast<uint8_t>(u >> 8);
  out[1] = static_cast<uint8_t>(u & 0xFF);
}
double getInt16(const uint8_t* in, double scale) {
  const int16_t v = static_cast<int16_t>(static_cast<uint16_t>((in[0] << 8) | in[1]));
  return v * scale;
}
uint16_t getUint16(const uint8_t* in) { return static_cast<uint16_t>((in[0] << 8) | in[1]); }

constexpr double kQuatScale = 1.0 / 32767.0;
constexpr double kQuatNormTolerance = 0.01;  // refuses zeros and garbage, never a quantised unit quaternion
constexpr double kGyroScale = 1e-3;
constexpr double kAccelScale = 1.0 / 500.0;
constexpr double kPosScale = 1e-4;
constexpr double kVelScale = 1e-3;

void putVec(const Vec3& v, double scale, uint16_t seq, uint8_t* out) {
  for (int i = 0; i < 3; ++i) putInt16(v[i], scale, out + 2 * i);
  out[6] = static_cast<uint8_t>(seq >> 8);
  out[7] = static_cast<uint8_t>(seq & 0xFF);
}
Vec3 getVec(const uint8_t* in, double scale) {
  return Vec3(getInt16(in, scale), getInt16(in + 2, scale), getInt16(in + 4, scale));
}

}  // namespace

std::array<ImuFrame, kImuFrameCount> encodeImu(const ImuSample& s, uint32_t base) {
  std::array<ImuFrame, kImuFrameCount> f;
  for (int i = 0; i < kImuFrameCount; ++i) f[i].can_id = base + static_cast<uint32_t>(i);
  const Quat q = s.orientation.normalized();
  putInt16(q.w(), kQuatScale, f[0].data.data());
  putInt16(q.x(), kQuatScale, f[0].data.data() + 2);
  putInt16(q.y(), kQuatScale, f[0].data.data() + 4);
  putInt16(q.z(), kQuatScale, f[0].data.data() + 6);
  putVec(s.gyro_B, kGyroScale, s.sequence, f[1].data.data());
  putVec(s.accel_B, kAccelScale, s.sequence, f[2].data.data());
  putVec(s.pos_W, kPosScale, s.sequence, f[3].data.data());
  putVec(s.vel_W, kVelScale, s.sequence, f[4].data.data());
  return f;
}

bool ImuAssembler::add(uint32_t can_id, const uint8_t* d, int length) {
  if (can_id & (CAN_EFF_FLAG | CAN_RTR_FLAG | CAN_ERR_FLAG)) return false;
  if (can_id < base_id_ || can_id >= base_id_ + kImuFrameCount || length != 8) return false;
  switch (can_id - base_id_) {
    case 0: {
      const Quat q(getInt16(d, kQuatScale), getInt16(d + 2, kQuatScale), getInt16(d + 4, kQuatScale),
                   getInt16(d + 6, kQuatScale));
      // int16 components at 1/32767 keep a unit quaternion's norm within 1e-4 of one.
      if (!(std::abs(q.norm() - 1.0) < kQuatNormTolerance)) {
        ++refused_quaternions_;
        have_quat_ = false;
        return false;
      }
      sample_.orientation = q;
      have_quat_ = true;
      break;
    }
    case 1:
      sample_.gyro_B = getVec(d, kGyroScale);
      gyro_seq_ = getUint16(d + 6);
      sample_.sequence = gyro_seq_;
      have_gyro_ = true;
      break;
    case 2:
      sample_.accel_B = getVec(d, kAccelScale);
      accel_seq_ = getUint16(d + 6);
      have_accel_ = true;
      break;
    case 3:
      sample_.pos_W = getVec(d, kPosScale);
      pos_seq_ = getUint16(d + 6);
      have_pos_ = true;
      break;
    case 4:
      sample_.vel_W = getVec(d, kVelScale);
      vel_seq_ = getUint16(d + 6);
      have_vel_ = true;
      break;
  }
  return true;
}

ImuSample ImuAssembler::sample() const {
  ImuSample s = sample_;
  if (s.orientation.norm() > 0.5) s.orientation.normalize();
  else s.orientation = Quat::Identity();
  const uint16_t body_age = static_cast<uint16_t>(gyro_seq_ - pos_seq_);  // wraps like the sequence numbers
  s.has_body_position = have_pos_ && have_vel_ && pos_seq_ == vel_seq_ && body_age <= 1;
  return s;
}

}  // namespace can
}  // namespace jump
