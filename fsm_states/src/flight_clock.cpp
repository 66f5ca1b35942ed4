#include "jump_fsm/flight_clock.h"

#include <algorithm>
#include <cmath>

namespace jump::fsm {

double flightClockRate(double z, double vz, double z_touchdown, double remaining_plan, double gravity, double dt) {
  if (!(remaining_plan > 0)) return 1.0;
  if (!std::isfinite(z) || !std::isfinite(vz) || !std::isfinite(z_touchdown)) return 1.0;
  const double disc = vz * vz + 2 * gravity * (z - z_touchdown);
  if (!(disc > 0)) return kFlightClockMaxRate;  // below the touchdown height and never climbing back to it
  const double remaining = (vz + std::sqrt(disc)) / gravity;
  if (!(remaining > dt)) return kFlightClockMaxRate;
  return std::clamp(remaining_plan / remaining, kFlightClockMinRate, kFlightClockMaxRate);
}

}  // namespace jump::fsm
