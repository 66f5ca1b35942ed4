// CAN frame decoding: motor replies (decodeReply, every motor model of the shipped CAN config), error frames
// (decodeErrorFrame), the IMU side channel (ImuAssembler), and the motor firmware's intake (MotorFirmware, the
// emulator's side of the protocol: special frames and commands). Input: records of
// kind (1 byte) | can_id (4) | length (1, signed: any value reaches the decoders) | data (8).
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <cstring>

#include <linux/can.h>

#include "fuzz_support.h"
#include "jump_can/can_bridge.h"
#include "jump_can/can_config.h"
#include "jump_can/can_socket.h"
#include "jump_can/imu_frames.h"
#include "jump_can/joint_mapping.h"
#include "jump_can/motor_codec.h"
#include "jump_can/motor_firmware.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static const jump::can::CanConfig config = jump::can::loadCanConfig(jump::can::defaultCanConfigPath());
  jump::fuzz::Bytes in(data, size);
  jump::can::ImuAssembler imu(config.imu.base_id);
  jump::can::MotorFirmware firmware(config.motors[0].motor_id, config.motors[0].ranges);
  double now = 0;
  while (in.left() >= 6) {
    const uint8_t kind = in.u8();
    const uint32_t can_id = in.get<uint32_t>();
    const int length = static_cast<int8_t>(in.u8());
    uint8_t payload[8];
    for (uint8_t& b : payload) b = in.u8();
    const int motor = kind % jump::kNumJoints;
    const jump::can::MotorSlot& slot = config.motors[motor];
    switch ((kind >> 4) & 3) {
      case 0: {  // a motor reply, decoded and mapped to the joint frame as the bus manager does
        jump::can::MotorReply r;
        if (jump::can::decodeReply(payload, length, slot.ranges, &r) == jump::can::DecodeError::kNone) {
          const jump::can::JointState s = jump::can::toJoint(slot.map, r);
          if (!std::isfinite(s.q) || !std::isfinite(s.qd) || !std::isfinite(s.tau)) std::abort();
        }
        break;
      }
      case 1: {  // an error frame
        struct can_frame f {};
        f.can_id = can_id | CAN_ERR_FLAG;
        f.can_dlc = static_cast<uint8_t>(length & 0x0f);
        std::memcpy(f.data, payload, 8);
        (void)jump::can::decodeErrorFrame(f);
        break;
      }
      case 2:  // the IMU channel
        if (imu.add(can_id, payload, length) && imu.complete()) {
          const jump::can::ImuSample s = imu.sample();
          if (!std::isfinite(s.orientation.norm())) std::abort();
          imu.reset();
        }
        break;
      default: {  // the firmware's side: commands and special frames
        now += (kind & 0x0f) * 0.002;
        const double raw = (can_id & 0xffff) * 1e-3 - 30.0;
        firmware.onFrame(payload, length, now, raw);
        const double tau = firmware.torque(raw, (can_id >> 16) * 1e-3 - 30.0, now);
        if (!std::isfinite(tau)) std::abort();
        (void)firmware.reply(raw, 0.0, now);
        jump::can::CommandPayload p;
        std::memcpy(p.data(), payload, 8);
        (void)jump::can::decodeCommand(p, slot.ranges);
        (void)jump::can::asSpecialFrame(p);
        break;
      }
    }
  }
  return 0;
}
