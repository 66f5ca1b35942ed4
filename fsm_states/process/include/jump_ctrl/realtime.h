#pragma once
// Real-time setup of the jump_ctrl process, as robot controllers do it (docs/controller.md, "Real time"):
// SCHED_FIFO priority, locked memory (mlockall MCL_CURRENT | MCL_FUTURE) and a CPU affinity. Each option is
// off unless asked for; a call that fails (EPERM without CAP_SYS_NICE / CAP_IPC_LOCK or RLIMIT_MEMLOCK, a CPU
// that does not exist) throws with the call and errno text: never ignored.
//
// LatenessHistogram: the loop's wake-up lateness (tick start - deadline) without allocation in the loop.
#include <pthread.h>

#include <array>
#include <cstdint>
#include <string>

namespace jump::fsm {

struct RealtimeOptions {
  int fifo_priority = 0;    // 1..99: SCHED_FIFO at that priority; 0: the default scheduler
  int cpu = -1;             // >= 0: pin the process to that CPU; -1: any CPU
  bool lock_memory = false; // mlockall(MCL_CURRENT | MCL_FUTURE)
  bool any() const { return fifo_priority > 0 || cpu >= 0 || lock_memory; }
};

// Applies `o` to the calling thread (priority, affinity; threads it starts later inherit them) and the
// process (memory). Throws std::runtime_error naming the failed call. Returns a one-line description.
std::string applyRealtime(const RealtimeOptions& o);
// The fields' ranges; "" when valid, else why not.
std::string checkRealtimeOptions(const RealtimeOptions& o);
// Keeps thread `thread` off `cpu` (the loop's): its affinity becomes the CPUs it may use except that one, so
// its work never shares the loop's CPU (caches, preemption). When `cpu` is the only one it may use it stays
// there. Throws std::runtime_error naming a failed call. Returns a one-line description.
std::string keepThreadOffCpu(pthread_t thread, int cpu);

// Histogram of non-negative durations (s): 1 us bins below 1 ms, 100 us bins below 100 ms, one overflow bin;
// the maximum is kept exactly. Quantiles are the upper edge of the bin holding them (1 us or 100 us
// resolution). Fixed size, no allocation.
class LatenessHistogram {
 public:
  void add(double seconds);
  void clear();
  int64_t count() const { return count_; }
  double max() const { return max_; }
  // q in [0, 1]; 0 when empty.
  double quantile(double q) const;

 private:
  static constexpr int kFine = 1000;    // 1 us bins: [0, 1 ms)
  static constexpr int kCoarse = 990;   // 100 us bins: [1 ms, 100 ms)
  std::array<int64_t, kFine + kCoarse + 1> bins_{};
  int64_t count_ = 0;
  double max_ = 0;
};

}  // namespace jump::fsm
