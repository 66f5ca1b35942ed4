#include "jump_ctrl/online_planning.h"

#include "jump_ctrl/realtime.h"

#include <pthread.h>
#include <sched.h>
#include <sys/resource.h>
#include <sys/syscall.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>

namespace jump::fsm {

const char* onlineStateName(OnlineState s) {
  switch (s) {
    case OnlineState::kIdle: return "idle";
    case OnlineState::kPlanning: return "planning";
    case OnlineState::kReady: return "ready";
    case OnlineState::kFailed: return "failed";
  }
  return "unknown";
}

namespace {

// The worker must never compete with the loop, and never becomes real-time (it is made before the loop's
// real-time setup; a SCHED_FIFO process's threads would inherit FIFO). kIdle: SCHED_IDLE runs only on CPU time
// nothing else wants and the loop's wake-up preempts it at once (at nice 19 under SCHED_OTHER a loop at
// default scheduling can wait milliseconds for it); nice 19 as well, for kernels without SCHED_IDLE. kBackground:
// SCHED_OTHER at nice 10, for a SCHED_FIFO loop, which preempts any SCHED_OTHER thread on waking, while the
// worker keeps a share beside the computer's other work. The planner runs on this thread (one planner thread).
void lowerWorkerPriority(WorkerPriority priority) {
  sched_param none{};
  const bool idle = priority == WorkerPriority::kIdle;
  if ((!idle || pthread_setschedparam(pthread_self(), SCHED_IDLE, &none) != 0) &&
      pthread_setschedparam(pthread_self(), SCHED_OTHER, &none) != 0)
    std::fprintf(stderr, "jump_ctrl: online planner: cannot leave the loop's scheduling class\n");
  const int nice = idle ? 19 : 10;
  if (setpriority(PRIO_PROCESS, static_cast<id_t>(syscall(SYS_gettid)), nice) != 0)
    std::fprintf(stderr, "jump_ctrl: online planner: cannot set nice %d\n", nice);
}

}  // namespace

const char* workerPriorityName(WorkerPriority p) {
  return p == WorkerPriority::kIdle ? "SCHED_IDLE, nice 19" : "SCHED_OTHER, nice 10";
}

OnlinePlanner::OnlinePlanner(OnlinePlanFunction plan, WorkerPriority priority)
    : plan_(std::move(plan)), priority_(priority) {
  worker_ = std::thread([this] { work(); });
}

OnlinePlanner::~OnlinePlanner() {
  progress_.cancel.store(true);
  stop_.store(true);
  worker_.join();
  for (OnlineResult* r : deferred_) delete r;
}

bool OnlinePlanner::request(const OnlineRequest& r) {
  if (busy_.load(std::memory_order_acquire)) return false;
  request_ = r;
  busy_.store(true, std::memory_order_release);
  return true;
}

void OnlinePlanner::retire(OnlineResult* r) {
  flushRetired();
  if (r == nullptr || retired_.retire(r)) return;
  for (OnlineResult*& d : deferred_)
    if (d == nullptr) return void(d = r);
  // Every slot and every deferred place taken: impossible while the worker drains every few ms; keeping the
  // object alive (a leak) is safer than freeing it in the loop.
}

std::string OnlinePlanner::keepWorkerOffCpu(int cpu) { return keepThreadOffCpu(worker_.native_handle(), cpu); }

void OnlinePlanner::flushRetired() {
  for (OnlineResult*& d : deferred_)
    if (d != nullptr && retired_.retire(d)) d = nullptr;
}

void OnlinePlanner::serve() {
  const auto t0 = std::chrono::steady_clock::now();
  progress_.evaluations.store(0);
  progress_.best_fitness.store(0);
  progress_.feasible.store(false);
  std::unique_ptr<OnlineResult> r;
  try {
    r = plan_(request_, &progress_);
  } catch (const std::exception& e) {
    r = std::make_unique<OnlineResult>();
    r->message = std::string("planning failed: ") + e.what();
  }
  if (!r) {
    r = std::make_unique<OnlineResult>();
    r->message = "planning produced no result";
  }
  r->request = request_;
  r->seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  delete done_.publish(r.release());  // a result the loop never took
  busy_.store(false, std::memory_order_release);
}

void OnlinePlanner::work() {
  lowerWorkerPriority(priority_);
  worker_nice_.store(getpriority(PRIO_PROCESS, static_cast<id_t>(syscall(SYS_gettid))));
  worker_policy_.store(sched_getscheduler(0));
  while (!stop_.load()) {
    retired_.drain();
    if (busy_.load(std::memory_order_acquire)) serve();
    else std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  retired_.drain();
}

}  // namespace jump::fsm
