#include "jump_ctrl/realtime.h"

#include <pthread.h>
#include <sched.h>
#include <sys/mman.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <stdexcept>

namespace jump::fsm {

std::string checkRealtimeOptions(const RealtimeOptions& o) {
  const int lo = sched_get_priority_min(SCHED_FIFO), hi = sched_get_priority_max(SCHED_FIFO);
  if (o.fifo_priority != 0 && (o.fifo_priority < lo || o.fifo_priority > hi))
    return "SCHED_FIFO priority " + std::to_string(o.fifo_priority) + " outside [" + std::to_string(lo) + ", " +
           std::to_string(hi) + "] (0 = off)";
  if (o.cpu < -1 || o.cpu >= CPU_SETSIZE) return "cpu " + std::to_string(o.cpu) + " outside [-1, " + std::to_string(CPU_SETSIZE - 1) + "]";
  return "";
}

namespace {
[[noreturn]] void fail(const std::string& call, int err, const std::string& hint) {
  throw std::runtime_error(call + " failed: " + std::strerror(err) + (err == EPERM || err == ENOMEM ? " (" + hint + ")" : std::string()));
}
}  // namespace

std::string applyRealtime(const RealtimeOptions& o) {
  const std::string bad = checkRealtimeOptions(o);
  if (!bad.empty()) throw std::runtime_error(bad);
  std::string done;
  // Memory first: the pages the loop touches stay resident, so no page fault stalls a tick later.
  if (o.lock_memory) {
    if (::mlockall(MCL_CURRENT | MCL_FUTURE) != 0)
      fail("mlockall(MCL_CURRENT | MCL_FUTURE)", errno, "needs CAP_IPC_LOCK or a large enough RLIMIT_MEMLOCK");
    done += "memory locked";
  }
  if (o.cpu >= 0) {
    cpu_set_t set;
    CPU_ZERO(&set);
    CPU_SET(o.cpu, &set);
    if (::sched_setaffinity(0, sizeof set, &set) != 0)
      fail("sched_setaffinity(cpu " + std::to_string(o.cpu) + ")", errno, "the CPU is outside this process's cpuset");
    done += std::string(done.empty() ? "" : ", ") + "cpu " + std::to_string(o.cpu);
  }
  if (o.fifo_priority > 0) {
    sched_param p{};
    p.sched_priority = o.fifo_priority;
    if (::sched_setscheduler(0, SCHED_FIFO, &p) != 0)
      fail("sched_setscheduler(SCHED_FIFO, " + std::to_string(o.fifo_priority) + ")", errno,
           "needs CAP_SYS_NICE or an RLIMIT_RTPRIO of at least the priority");
    done += std::string(done.empty() ? "" : ", ") + "SCHED_FIFO " + std::to_string(o.fifo_priority);
  }
  return done.empty() ? "default scheduling" : done;
}

std::string keepThreadOffCpu(pthread_t thread, int cpu) {
  if (cpu < 0 || cpu >= CPU_SETSIZE)
    throw std::runtime_error("cpu " + std::to_string(cpu) + " outside [0, " + std::to_string(CPU_SETSIZE - 1) + "]");
  cpu_set_t set;
  CPU_ZERO(&set);
  if (const int err = pthread_getaffinity_np(thread, sizeof set, &set); err != 0)
    fail("pthread_getaffinity_np", err, "the thread is not this process's");
  if (!CPU_ISSET(cpu, &set)) return "off cpu " + std::to_string(cpu) + " already";
  CPU_CLR(cpu, &set);
  if (CPU_COUNT(&set) == 0) return "on cpu " + std::to_string(cpu) + " (its only CPU)";
  if (const int err = pthread_setaffinity_np(thread, sizeof set, &set); err != 0)
    fail("pthread_setaffinity_np(all but cpu " + std::to_string(cpu) + ")", err, "the CPUs are outside this process's cpuset");
  return "off cpu " + std::to_string(cpu) + " (" + std::to_string(CPU_COUNT(&set)) + " CPUs)";
}

void LatenessHistogram::add(double s) {
  if (!(s > 0)) s = 0;  // early (or NaN): counted as on time
  const double us = s * 1e6;
  int bin;
  if (us < kFine) bin = static_cast<int>(us);
  else if (us < kFine + 100.0 * kCoarse) bin = kFine + static_cast<int>((us - kFine) / 100.0);
  else bin = kFine + kCoarse;
  ++bins_[bin];
  ++count_;
  max_ = std::max(max_, s);
}

void LatenessHistogram::clear() {
  bins_.fill(0);
  count_ = 0;
  max_ = 0;
}

double LatenessHistogram::quantile(double q) const {
  if (count_ == 0) return 0;
  q = std::min(1.0, std::max(0.0, q));
  // The smallest bin whose cumulative count reaches ceil(q n) (at least 1).
  const int64_t rank = std::max<int64_t>(1, static_cast<int64_t>(std::ceil(q * static_cast<double>(count_))));
  int64_t seen = 0;
  for (int b = 0; b < static_cast<int>(bins_.size()); ++b) {
    seen += bins_[b];
    if (seen < rank) continue;
    double upper_us;
    if (b < kFine) upper_us = b + 1;
    else if (b < kFine + kCoarse) upper_us = kFine + 100.0 * (b - kFine + 1);
    else return max_;
    return std::min(max_, upper_us * 1e-6);
  }
  return max_;
}

}  // namespace jump::fsm
