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

// The worker must never compete with the loop. SCHED_IDLE: it runs only on CPU time nothing else wants, and
// the loop's wake-up preempts it at once (at nice 19 under SCHED_OTHER the waking loop can wait milliseconds
// for it, and a SCHED_FIFO process's threads would inherit FIFO). Nice 19 as well, for kernels without
// SCHED_IDLE. The planner runs on this thread (one planner thread).
void lowerWorkerPriority() {
  sched_param none{};
  if (pthread_setschedparam(pthread_self(), SCHED_IDLE, &none) != 0 &&
      pthread_setschedparam(pthread_self(), SCHED_OTHER, &none) != 0)
    std::fprintf(stderr, "jump_ctrl: online planner: cannot leave the loop's scheduling class\n");
  if (setpriority(PRIO_PROCESS, static_cast<id_t>(syscall(SYS_gettid)), 19) != 0)
    std::fprintf(stderr, "jump_ctrl: online planner: cannot set nice 19\n");
}

}  // namespace

OnlinePlanner::OnlinePlanner(OnlinePlanFunction plan) : plan_(std::move(plan)) {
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
  lowerWorkerPriority();
  while (!stop_.load()) {
    retired_.drain();
    if (busy_.load(std::memory_order_acquire)) serve();
    else std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  retired_.drain();
}

}  // namespace jump::fsm
