#pragma once
// Lock-free handoff of heap objects between a worker thread and the control loop (jump_ctrl online
// planning). The worker allocates and frees; the loop only exchanges pointers: no allocation, lock or wait
// on its side.
#include <array>
#include <atomic>
#include <cstddef>

namespace jump::fsm {

// One slot, worker -> loop. publish() puts an object in and returns the one the loop never took (the worker
// frees it); take() empties the slot.
template <class T>
class HandoffSlot {
  static_assert(std::atomic<T*>::is_always_lock_free, "the loop side must not lock");

 public:
  HandoffSlot() = default;
  HandoffSlot(const HandoffSlot&) = delete;
  HandoffSlot& operator=(const HandoffSlot&) = delete;
  ~HandoffSlot() { delete slot_.exchange(nullptr); }

  T* publish(T* object) { return slot_.exchange(object, std::memory_order_acq_rel); }
  T* take() { return slot_.exchange(nullptr, std::memory_order_acq_rel); }

 private:
  std::atomic<T*> slot_{nullptr};
};

// Objects the loop is done with, loop -> worker. retire() puts one in a free slot (false when all N are
// taken: the caller keeps it and retries); the worker's drain() frees them.
template <class T, size_t N>
class RetireSlots {
  static_assert(std::atomic<T*>::is_always_lock_free, "the loop side must not lock");

 public:
  RetireSlots() = default;
  RetireSlots(const RetireSlots&) = delete;
  RetireSlots& operator=(const RetireSlots&) = delete;
  ~RetireSlots() { drain(); }

  bool retire(T* object) {
    if (object == nullptr) return true;
    for (std::atomic<T*>& s : slots_) {
      T* empty = nullptr;
      if (s.compare_exchange_strong(empty, object, std::memory_order_acq_rel)) return true;
    }
    return false;
  }
  // Worker side: frees every retired object; returns how many.
  size_t drain() {
    size_t n = 0;
    for (std::atomic<T*>& s : slots_)
      if (T* p = s.exchange(nullptr, std::memory_order_acq_rel)) delete p, ++n;
    return n;
  }

 private:
  std::array<std::atomic<T*>, N> slots_{};
};

}  // namespace jump::fsm
