#pragma once
// Time on the wire of the per-tick exchange (docs/can-wiring.md "Bus budget"). A classic CAN data frame with
// an 11-bit id and n data bytes has 47 + 8n bits (SOF, id, RTR, IDE, r0, DLC, data, CRC + delimiter, ACK slot +
// delimiter, EOF, intermission) and, worst case, one stuff bit per 4 bits of the 34 + 8n stuffed bits after the
// first (SOF..CRC): floor((34 + 8n - 1) / 4).
namespace jump {
namespace can {

int frameBitsNominal(int data_bytes);
int frameBitsWorstCase(int data_bytes);

struct BusBudget {
  int bits_per_tick_nominal = 0;   // one bus: its 3 commands + 3 replies
  int bits_per_tick_worst = 0;
  double wire_time_nominal_s = 0;  // at the bitrate
  double wire_time_worst_s = 0;
  double load_nominal = 0;         // fraction of the control period
  double load_worst = 0;
};
// `motors_per_bus` commands of 8 bytes and replies of `reply_bytes` (6, or 7 with bus voltage) per tick.
BusBudget busBudget(int bitrate, double control_period_s, int motors_per_bus = 3, int reply_bytes = 6);

}  // namespace can
}  // namespace jump
