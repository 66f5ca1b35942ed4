// Counts heap allocations of the calling process for "this must not allocate" tests. Linking
// allocation_counter.cpp into a test executable replaces the global operator new/delete; counting is off
// until start() so that gtest's own set-up is not counted.
#pragma once

namespace jump::testing {

class AllocationCounter {
 public:
  // Resets the count and starts counting every operator new (all threads).
  static void start();
  // Stops counting; returns the allocations seen since start().
  static long stop();
};

}  // namespace jump::testing
