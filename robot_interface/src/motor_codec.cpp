#include "jump_can/motor_codec.h"

#include <algorithm>
#include <cmath>

namespace jump {
namespace can {

uint32_t floatToUint(double x, const Range& range, int bits) {
  const double max_code = static_cast<double>((1u << bits) - 1u);
  // NaN maps to zero clamped into the range instead of an undefined code: no gain, no torque, and a position
  // or speed target of zero, never an end of the range (-12.5 rad, -24 Nm).
  const double clamped = std::clamp(std::isnan(x) ? 0.0 : x, range.min, range.max);
  const double code = std::round((clamped - range.min) * max_code / range.span());
  return static_cast<uint32_t>(std::clamp(code, 0.0, max_code));
}

double uintToFloat(uint32_t code, const Range& range, int bits) {
  const double max_code = static_cast<double>((1u << bits) - 1u);
  return static_cast<double>(code) * range.span() / max_code + range.min;
}

CommandPayload encodeCommand(const MotorCommand& c, const MotorRanges& r, int* clamped) {
  if (clamped) {
    *clamped = !r.position.contains(c.p_des) + !r.velocity.contains(c.v_des) + !r.kp.contains(c.kp) +
               !r.kd.contains(c.kd) + !r.torque.contains(c.t_ff);
  }
  const uint32_t p = floatToUint(c.p_des, r.position, 16);
  const uint32_t v = floatToUint(c.v_des, r.velocity, 12);
  const uint32_t kp = floatToUint(c.kp, r.kp, 12);
  const uint32_t kd = floatToUint(c.kd, r.kd, 12);
  const uint32_t t = floatToUint(c.t_ff, r.torque, 12);
  return CommandPayload{static_cast<uint8_t>(p >> 8),
                        static_cast<uint8_t>(p & 0xFF),
                        static_cast<uint8_t>(v >> 4),
                        static_cast<uint8_t>(((v & 0xF) << 4) | (kp >> 8)),
                        static_cast<uint8_t>(kp & 0xFF),
                        static_cast<uint8_t>(kd >> 4),
                        static_cast<uint8_t>(((kd & 0xF) << 4) | (t >> 8)),
                        static_cast<uint8_t>(t & 0xFF)};
}

MotorCommand decodeCommand(const CommandPayload& d, const MotorRanges& r) {
  const uint32_t p = (uint32_t{d[0]} << 8) | d[1];
  const uint32_t v = (uint32_t{d[2]} << 4) | (d[3] >> 4);
  const uint32_t kp = ((uint32_t{d[3]} & 0xF) << 8) | d[4];
  const uint32_t kd = (uint32_t{d[5]} << 4) | (d[6] >> 4);
  const uint32_t t = ((uint32_t{d[6]} & 0xF) << 8) | d[7];
  MotorCommand c;
  c.p_des = uintToFloat(p, r.position, 16);
  c.v_des = uintToFloat(v, r.velocity, 12);
  c.kp = uintToFloat(kp, r.kp, 12);
  c.kd = uintToFloat(kd, r.kd, 12);
  c.t_ff = uintToFloat(t, r.torque, 12);
  return c;
}

std::array<uint8_t, kReplyLengthWithVoltage> encodeReply(const MotorReply& reply, const MotorRanges& r,
                                                          int* length) {
  const uint32_t p = floatToUint(reply.position, r.position, 16);
  const uint32_t v = floatToUint(reply.velocity, r.velocity, 12);
  const uint32_t t = floatToUint(reply.torque, r.torque, 12);
  std::array<uint8_t, kReplyLengthWithVoltage> d{static_cast<uint8_t>(reply.motor_id),
                                                 static_cast<uint8_t>(p >> 8),
                                                 static_cast<uint8_t>(p & 0xFF),
                                                 static_cast<uint8_t>(v >> 4),
                                                 static_cast<uint8_t>(((v & 0xF) << 4) | (t >> 8)),
                                                 static_cast<uint8_t>(t & 0xFF),
                                                 0};
  *length = kReplyLength;
  if (reply.bus_voltage) {
    d[6] = static_cast<uint8_t>(std::clamp(std::lround(*reply.bus_voltage * 5.0), 0L, 255L));
    *length = kReplyLengthWithVoltage;
  }
  return d;
}

DecodeError decodeReply(const uint8_t* d, int length, const MotorRanges& r, MotorReply* reply) {
  if (length != kReplyLength && length != kReplyLengthWithVoltage) return DecodeError::kWrongLength;
  const uint32_t p = (uint32_t{d[1]} << 8) | d[2];
  const uint32_t v = (uint32_t{d[3]} << 4) | (d[4] >> 4);
  const uint32_t t = ((uint32_t{d[4]} & 0xF) << 8) | d[5];
  reply->motor_id = d[0];
  reply->position = uintToFloat(p, r.position, 16);
  reply->velocity = uintToFloat(v, r.velocity, 12);
  reply->torque = uintToFloat(t, r.torque, 12);
  reply->bus_voltage.reset();
  if (length == kReplyLengthWithVoltage) reply->bus_voltage = d[6] / 5.0;
  return DecodeError::kNone;
}

CommandPayload specialFramePayload(SpecialFrame which) {
  return CommandPayload{0xFF, 0xFF, 0xFF, 0xFF, 0xFF, 0xFF, 0xFF, static_cast<uint8_t>(which)};
}

std::optional<SpecialFrame> asSpecialFrame(const CommandPayload& d) {
  for (int i = 0; i < 7; ++i) {
    if (d[i] != 0xFF) return std::nullopt;
  }
  switch (d[7]) {
    case 0xFC: return SpecialFrame::kEnterMotorMode;
    case 0xFD: return SpecialFrame::kExitMotorMode;
    case 0xFE: return SpecialFrame::kSetZero;
    default: return std::nullopt;
  }
}

const char* specialFrameName(SpecialFrame which) {
  switch (which) {
    case SpecialFrame::kEnterMotorMode: return "enter_motor_mode";
    case SpecialFrame::kExitMotorMode: return "exit_motor_mode";
    case SpecialFrame::kSetZero: return "set_zero";
  }
  return "?";
}

}  // namespace can
}  // namespace jump
