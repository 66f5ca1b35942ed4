#pragma once
// Online planning for jump_ctrl: a worker thread plans a task the library misses while the 1 kHz loop runs
// on. The loop hands a request over and takes the finished result without allocating, locking or waiting
// (plan_handoff.h); the worker allocates every result and frees the ones the loop retires. What a plan is
// (planner, checks, judge) is the injected OnlinePlanFunction (apps/jump_ctrl/ wires the planner).
#include <atomic>
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <thread>
#include <type_traits>

#include "jump/jump_task.h"
#include "jump/library_index.h"
#include "jump/trajectory.h"
#include "jump_ctrl/plan_handoff.h"

namespace jump::fsm {

enum class OnlineState : int32_t { kIdle = 0, kPlanning = 1, kReady = 2, kFailed = 3 };
const char* onlineStateName(OnlineState s);  // "idle", "planning", "ready", "failed"

struct OnlineRequest {
  JumpTask task;
  uint32_t sequence = 0;
};
static_assert(std::is_trivially_copyable_v<OnlineRequest>, "the loop copies a request without allocating");

// A finished plan: played when `passed`, else `message` says why not. Made by the worker.
struct OnlineResult {
  OnlineRequest request;
  bool passed = false;
  Trajectory trajectory;
  LibraryEntry entry;    // its id ("online_<sequence>") is reported as the jump's selected_entry
  std::string message;   // what the plan came to: the checks it passed, or the one it failed
  double seconds = 0;    // s of wall clock from the request to the result
};

// The planner's progress, written by the worker, read by the loop (lock-free atomics).
struct OnlineProgress {
  std::atomic<long> evaluations{0};
  std::atomic<double> best_fitness{0};
  std::atomic<bool> feasible{false};
  std::atomic<bool> cancel{false};  // set at shutdown: the plan function should give up soon
};

// Runs on the worker: plans the request, fills a result (passed or why not). May throw: the exception's
// text becomes a failed result.
using OnlinePlanFunction = std::function<std::unique_ptr<OnlineResult>(const OnlineRequest&, OnlineProgress*)>;

// How the worker yields the CPU to the loop (docs/library.md, "Online planning").
enum class WorkerPriority {
  kIdle,        // SCHED_IDLE at nice 19: CPU time nothing else wants (a loop at default scheduling); starves on a
                // busy computer
  kBackground,  // SCHED_OTHER at nice 10: a small fair share beside other work; for a SCHED_FIFO loop, whose
                // wake-up preempts it at once
};
const char* workerPriorityName(WorkerPriority p);

class OnlinePlanner {
 public:
  // Starts the worker, which lowers itself to `priority` (never real-time), so the loop keeps its deadline.
  explicit OnlinePlanner(OnlinePlanFunction plan, WorkerPriority priority = WorkerPriority::kIdle);
  ~OnlinePlanner();  // cancels a plan in progress, joins the worker, frees every result
  OnlinePlanner(const OnlinePlanner&) = delete;
  OnlinePlanner& operator=(const OnlinePlanner&) = delete;

  // Loop side: no allocation, lock or wait.
  bool request(const OnlineRequest& r);  // false while a plan is being made
  bool busy() const { return busy_.load(std::memory_order_acquire); }
  OnlineResult* take() { return done_.take(); }  // the next finished result (the caller owns it) or nullptr
  void retire(OnlineResult* r);                   // a result the loop is done with, freed by the worker
  const OnlineProgress& progress() const { return progress_; }
  // Keeps the worker off the loop's CPU (keepThreadOffCpu, realtime.h); called once after the real-time setup.
  std::string keepWorkerOffCpu(int cpu);
  // The worker's scheduling policy and nice as it set them (-1 / 0 until it has started).
  int workerPolicy() const { return worker_policy_.load(); }
  int workerNice() const { return worker_nice_.load(); }

 private:
  void work();
  void serve();
  void flushRetired();

  OnlinePlanFunction plan_;
  WorkerPriority priority_;
  std::atomic<int> worker_policy_{-1}, worker_nice_{0};
  OnlineRequest request_;      // written by the loop while !busy_, read by the worker while busy_
  std::atomic<bool> busy_{false};
  std::atomic<bool> stop_{false};
  OnlineProgress progress_;
  HandoffSlot<OnlineResult> done_;
  RetireSlots<OnlineResult, 8> retired_;
  std::array<OnlineResult*, 8> deferred_{};  // loop-only: retired while every slot was taken
  std::thread worker_;
};

}  // namespace jump::fsm
