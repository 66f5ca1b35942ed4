#include "jump_can/bus_budget.h"

namespace jump {
namespace can {

int frameBitsNominal(int n) { return 47 + 8 * n; }
int frameBitsWorstCase(int n) { return frameBitsNominal(n) + (34 + 8 * n - 1) / 4; }

BusBudget busBudget(int bitrate, double period, int motors_per_bus, int reply_bytes) {
  BusBudget b;
  b.bits_per_tick_nominal = motors_per_bus * (frameBitsNominal(8) + frameBitsNominal(reply_bytes));
  b.bits_per_tick_worst = motors_per_bus * (frameBitsWorstCase(8) + frameBitsWorstCase(reply_bytes));
  b.wire_time_nominal_s = static_cast<double>(b.bits_per_tick_nominal) / bitrate;
  b.wire_time_worst_s = static_cast<double>(b.bits_per_tick_worst) / bitrate;
  b.load_nominal = b.wire_time_nominal_s / period;
  b.load_worst = b.wire_time_worst_s / period;
  return b;
}

}  // namespace can
}  // namespace jump
