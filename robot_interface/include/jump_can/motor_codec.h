#pragma once
// MIT Mini Cheetah motor protocol (Ben Katz's motor-controller firmware), docs/can-wiring.md "Frames".
// Command, 8 bytes, big-endian bit fields p 16, v 12, kp 12, kd 12, t_ff 12:
//   [p>>8, p&0xFF, v>>4, (v&0xF)<<4 | kp>>8, kp&0xFF, kd>>4, (kd&0xF)<<4 | t>>8, t&0xFF]
// Reply, 6 bytes (newer firmware: a 7th byte, bus voltage): [id, p>>8, p&0xFF, v>>4, (v&0xF)<<4 | t>>8, t&0xFF]
// Encoding u = round((x - min) * (2^bits - 1) / (max - min)) after clamping x to [min, max]. (The reference
// firmware truncates instead of rounding; the two differ by at most one code.) All values are in the MOTOR's
// frame: rad, rad/s, Nm at the motor controller's output shaft (after its planetary stage).
#include <array>
#include <cstdint>
#include <optional>
#include <string>

namespace jump {
namespace can {

constexpr int kCommandLength = 8;
constexpr int kReplyLength = 6;
constexpr int kReplyLengthWithVoltage = 7;

// Value ranges of one motor model / firmware build (config/robot_interface/can.yaml, motor_models).
struct Range {
  double min = 0, max = 0;
  double span() const { return max - min; }
  bool contains(double x) const { return x >= min && x <= max; }
};
struct MotorRanges {
  Range position;  // rad
  Range velocity;  // rad/s
  Range kp;        // Nm/rad
  Range kd;        // Nm s/rad
  Range torque;    // Nm (command feed-forward and reply torque)
};

// Motor-frame impedance command: tau = kp (p_des - p) + kd (v_des - v) + t_ff.
struct MotorCommand {
  double p_des = 0, v_des = 0, kp = 0, kd = 0, t_ff = 0;
};
struct MotorReply {
  int motor_id = 0;
  double position = 0, velocity = 0, torque = 0;  // rad, rad/s, Nm
  std::optional<double> bus_voltage;               // V, 7th byte when present
};

using CommandPayload = std::array<uint8_t, kCommandLength>;

// Unsigned fixed-point code of x in `range` with `bits` bits; x is clamped first.
uint32_t floatToUint(double x, const Range& range, int bits);
double uintToFloat(uint32_t code, const Range& range, int bits);

// Encodes a command; counts in *clamped how many of its 5 fields were outside their range (may be null).
CommandPayload encodeCommand(const MotorCommand& command, const MotorRanges& ranges, int* clamped = nullptr);
MotorCommand decodeCommand(const CommandPayload& payload, const MotorRanges& ranges);

// Reply bytes (6 bytes, or 7 when bus_voltage is set; voltage code = volts * 5, clamped to 0..255).
std::array<uint8_t, kReplyLengthWithVoltage> encodeReply(const MotorReply& reply, const MotorRanges& ranges,
                                                          int* length);
// Why a frame was refused.
enum class DecodeError { kNone, kWrongLength };
// Decodes a reply of `length` bytes (6 or 7); anything else is kWrongLength.
DecodeError decodeReply(const uint8_t* data, int length, const MotorRanges& ranges, MotorReply* reply);

// Special frames: FF FF FF FF FF FF FF xx.
enum class SpecialFrame : uint8_t { kEnterMotorMode = 0xFC, kExitMotorMode = 0xFD, kSetZero = 0xFE };
CommandPayload specialFramePayload(SpecialFrame which);
// The special frame an 8-byte payload is, if it is one.
std::optional<SpecialFrame> asSpecialFrame(const CommandPayload& payload);
const char* specialFrameName(SpecialFrame which);

}  // namespace can
}  // namespace jump
