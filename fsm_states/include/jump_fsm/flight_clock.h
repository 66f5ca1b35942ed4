// The flight reference clock of jumps over obstacles (docs/controller.md "Jumps over obstacles"): instead of the
// planned time, the flight reference advances so that it reaches the planned touchdown when the measured body
// does, whatever the take-off error made of the flight.
#pragma once

namespace jump::fsm {

constexpr double kFlightClockMinRate = 0.5;  // slowest: a fall twice as long as planned is still followed
constexpr double kFlightClockMaxRate = 2.0;  // fastest: the body is at (or below) the touchdown height now

// Rate d(clock)/dt of the flight reference clock. z, vz: B's height (m) and vertical velocity (m/s, up positive)
// in the world frame W, over the ground the robot took off from; z_touchdown: B's planned height at touchdown;
// remaining_plan: planned flight time still ahead of the clock (s); gravity (m/s^2); dt: control period (s).
// The ballistic CoM needs T with z + vz T - g T^2 / 2 = z_touchdown; the rate is remaining_plan / T, bounded.
//  - the plan's touchdown is behind the clock: 1 (the planned clock; touchdown detection takes over);
//  - a non-finite estimate: 1 (the planned clock: never let a bad estimate stretch the flight);
//  - B below the touchdown height without the speed to climb back, or reaching it within dt: the fastest rate
//    (contact is now).
double flightClockRate(double z, double vz, double z_touchdown, double remaining_plan, double gravity, double dt);

}  // namespace jump::fsm
