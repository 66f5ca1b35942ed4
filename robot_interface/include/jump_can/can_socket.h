#pragma once
// A raw SocketCAN socket (PF_CAN, SOCK_RAW, CAN_RAW) bound to one interface: RAII, move-only, non-blocking.
// Setup is a straight line of checked steps (socket, ifindex, filters, error mask, bind); every failure
// throws CanError carrying the step and strerror(errno); the descriptor never leaks when setup throws.
// Received sizes are checked against CAN_MTU; EINTR is retried.
#include <chrono>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

#include <linux/can.h>

namespace jump {
namespace can {

class CanError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// One kernel receive filter: a frame matches when (received_id & mask) == (id & mask).
struct CanFilter {
  uint32_t id = 0;
  uint32_t mask = 0;
};
// Standard 11-bit data frames with exactly `id` (no extended, no RTR frames).
CanFilter exactStandardId(uint32_t id);

struct CanSocketOptions {
  std::vector<CanFilter> filters;  // empty: receive every frame
  bool receive_error_frames = true;  // CAN_RAW_ERR_FILTER = CAN_ERR_MASK
  bool receive_own_messages = false;
};

// What one received error frame says (linux/can/error.h classes).
struct BusErrorInfo {
  uint32_t error_class = 0;  // CAN_ERR_* bits of the frame's id
  bool bus_off = false;
  bool error_passive = false;
  bool warning = false;
  std::string description;   // human-readable, e.g. "bus-off; controller: rx error-passive"
};
BusErrorInfo decodeErrorFrame(const struct can_frame& frame);

class CanSocket {
 public:
  // Opens and binds; throws CanError.
  CanSocket(const std::string& interface, const CanSocketOptions& options = {});
  // Takes ownership of an open descriptor that carries whole struct can_frame records (tests and fuzzing: one
  // end of a SOCK_SEQPACKET socketpair stands in for a bus). `name` is the interface name reported. Throws
  // CanError when fd < 0.
  static CanSocket adopt(int fd, const std::string& name);
  ~CanSocket();
  CanSocket(const CanSocket&) = delete;
  CanSocket& operator=(const CanSocket&) = delete;
  CanSocket(CanSocket&& other) noexcept;
  CanSocket& operator=(CanSocket&& other) noexcept;

  const std::string& interface() const { return interface_; }
  int fd() const { return fd_; }

  // Queues one classic CAN frame. False when the kernel's transmit queue is full (EAGAIN/ENOBUFS, counted);
  // throws CanError on any other failure.
  bool send(const struct can_frame& frame);
  bool send(uint32_t can_id, const uint8_t* data, int length);
  // Non-blocking: one frame if one is waiting. Frames of the wrong size (CAN FD, truncated) are dropped and
  // counted as malformed.
  bool receive(struct can_frame* frame);
  // Waits up to `timeout` for a frame to be readable (poll, EINTR retried with the remaining time).
  bool waitReadable(std::chrono::nanoseconds timeout) const;

  uint64_t txQueueFull() const { return tx_queue_full_; }
  uint64_t malformedReceived() const { return malformed_; }

 private:
  CanSocket() = default;
  void close() noexcept;
  std::string interface_;
  int fd_ = -1;
  uint64_t tx_queue_full_ = 0;
  uint64_t malformed_ = 0;
};

// Waits until any of `fds` is readable or `timeout` passes; returns the readable flags (EINTR retried).
std::vector<bool> waitAnyReadable(const std::vector<int>& fds, std::chrono::nanoseconds timeout);

}  // namespace can
}  // namespace jump
