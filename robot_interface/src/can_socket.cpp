#include "jump_can/can_socket.h"

#include <cerrno>
#include <cstring>
#include <utility>

#include <fcntl.h>
#include <linux/can/error.h>
#include <linux/can/raw.h>
#include <net/if.h>
#include <poll.h>
#include <sys/ioctl.h>
#include <sys/socket.h>
#include <unistd.h>

namespace jump {
namespace can {
namespace {

[[noreturn]] void fail(const std::string& interface, const char* step, int error) {
  throw CanError("CAN " + interface + ": " + step + " failed: " + std::strerror(error));
}

// Closes the descriptor unless released: no leak when a later setup step throws.
class FdGuard {
 public:
  explicit FdGuard(int fd) : fd_(fd) {}
  ~FdGuard() {
    if (fd_ >= 0) ::close(fd_);
  }
  int release() { return std::exchange(fd_, -1); }
  int get() const { return fd_; }
 private:
  int fd_;
};

template <typename T>
void setOption(int fd, int level, int name, const T* value, socklen_t size, const std::string& interface,
               const char* step) {
  if (::setsockopt(fd, level, name, value, size) < 0) fail(interface, step, errno);
}

}  // namespace

CanFilter exactStandardId(uint32_t id) {
  return CanFilter{id & CAN_SFF_MASK, CAN_SFF_MASK | CAN_EFF_FLAG | CAN_RTR_FLAG};
}

CanSocket::CanSocket(const std::string& interface, const CanSocketOptions& options) : interface_(interface) {
  if (interface.empty() || interface.size() >= IFNAMSIZ) {
    throw CanError("CAN interface name '" + interface + "' is empty or longer than " +
                   std::to_string(IFNAMSIZ - 1) + " characters");
  }
  FdGuard fd(::socket(PF_CAN, SOCK_RAW | SOCK_NONBLOCK | SOCK_CLOEXEC, CAN_RAW));
  if (fd.get() < 0) fail(interface, "socket(PF_CAN, SOCK_RAW, CAN_RAW) (is the can/can-raw module loaded?)", errno);

  const unsigned int ifindex = ::if_nametoindex(interface.c_str());
  if (ifindex == 0) fail(interface, "if_nametoindex", errno);

  // Filters: none given means receive everything; the kernel default is one match-all filter.
  if (!options.filters.empty()) {
    std::vector<struct can_filter> filters;
    for (const CanFilter& f : options.filters) filters.push_back({f.id, f.mask});
    setOption(fd.get(), SOL_CAN_RAW, CAN_RAW_FILTER, filters.data(),
              static_cast<socklen_t>(filters.size() * sizeof(struct can_filter)), interface, "CAN_RAW_FILTER");
  }
  const can_err_mask_t err_mask = options.receive_error_frames ? CAN_ERR_MASK : 0;
  setOption(fd.get(), SOL_CAN_RAW, CAN_RAW_ERR_FILTER, &err_mask, sizeof(err_mask), interface,
            "CAN_RAW_ERR_FILTER");
  const int own = options.receive_own_messages ? 1 : 0;
  setOption(fd.get(), SOL_CAN_RAW, CAN_RAW_RECV_OWN_MSGS, &own, sizeof(own), interface, "CAN_RAW_RECV_OWN_MSGS");

  struct sockaddr_can addr {};
  addr.can_family = AF_CAN;
  addr.can_ifindex = static_cast<int>(ifindex);
  if (::bind(fd.get(), reinterpret_cast<struct sockaddr*>(&addr), sizeof(addr)) < 0) fail(interface, "bind", errno);
  fd_ = fd.release();
}

CanSocket CanSocket::adopt(int fd, const std::string& name) {
  if (fd < 0) throw CanError("CAN " + name + ": adopt of an invalid descriptor");
  CanSocket s;
  s.interface_ = name;
  s.fd_ = fd;
  return s;
}

CanSocket::~CanSocket() { close(); }

CanSocket::CanSocket(CanSocket&& other) noexcept
    : interface_(std::move(other.interface_)),
      fd_(std::exchange(other.fd_, -1)),
      tx_queue_full_(other.tx_queue_full_),
      malformed_(other.malformed_) {}

CanSocket& CanSocket::operator=(CanSocket&& other) noexcept {
  if (this != &other) {
    close();
    interface_ = std::move(other.interface_);
    fd_ = std::exchange(other.fd_, -1);
    tx_queue_full_ = other.tx_queue_full_;
    malformed_ = other.malformed_;
  }
  return *this;
}

void CanSocket::close() noexcept {
  if (fd_ >= 0) ::close(fd_);
  fd_ = -1;
}

bool CanSocket::send(const struct can_frame& frame) {
  if (fd_ < 0) throw CanError("CAN " + interface_ + ": send on a closed socket");
  for (;;) {
    const ssize_t n = ::write(fd_, &frame, CAN_MTU);
    if (n == static_cast<ssize_t>(CAN_MTU)) return true;
    if (n < 0 && errno == EINTR) continue;
    if (n < 0 && (errno == EAGAIN || errno == EWOULDBLOCK || errno == ENOBUFS)) {
      ++tx_queue_full_;
      return false;
    }
    if (n < 0) fail(interface_, "write", errno);
    throw CanError("CAN " + interface_ + ": short write of " + std::to_string(n) + " bytes, expected " +
                   std::to_string(CAN_MTU));
  }
}

bool CanSocket::send(uint32_t can_id, const uint8_t* data, int length) {
  if (length < 0 || length > CAN_MAX_DLEN) {
    throw CanError("CAN " + interface_ + ": payload of " + std::to_string(length) + " bytes (classic CAN: 0..8)");
  }
  struct can_frame frame {};
  frame.can_id = can_id;
  frame.can_dlc = static_cast<uint8_t>(length);
  std::memcpy(frame.data, data, static_cast<size_t>(length));
  return send(frame);
}

bool CanSocket::receive(struct can_frame* frame) {
  if (fd_ < 0) throw CanError("CAN " + interface_ + ": receive on a closed socket");
  for (;;) {
    // Room for a CAN FD frame so an FD frame is seen whole and refused, not truncated into a classic one.
    struct canfd_frame buffer {};
    const ssize_t n = ::read(fd_, &buffer, sizeof(buffer));
    if (n < 0 && errno == EINTR) continue;
    if (n < 0 && (errno == EAGAIN || errno == EWOULDBLOCK)) return false;
    if (n < 0) fail(interface_, "read", errno);
    if (n != static_cast<ssize_t>(CAN_MTU) || buffer.len > CAN_MAX_DLEN) {
      ++malformed_;
      continue;
    }
    std::memcpy(frame, &buffer, CAN_MTU);
    return true;
  }
}

bool CanSocket::waitReadable(std::chrono::nanoseconds timeout) const {
  return waitAnyReadable({fd_}, timeout).at(0);
}

std::vector<bool> waitAnyReadable(const std::vector<int>& fds, std::chrono::nanoseconds timeout) {
  using Clock = std::chrono::steady_clock;
  std::vector<struct pollfd> pfds;
  for (int fd : fds) pfds.push_back({fd, POLLIN, 0});
  const auto deadline = Clock::now() + timeout;
  for (;;) {
    const auto left = std::chrono::duration_cast<std::chrono::nanoseconds>(deadline - Clock::now());
    struct timespec ts {};
    if (left.count() > 0) {
      ts.tv_sec = static_cast<time_t>(left.count() / 1000000000);
      ts.tv_nsec = static_cast<long>(left.count() % 1000000000);
    }
    const int n = ::ppoll(pfds.data(), pfds.size(), &ts, nullptr);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) throw CanError(std::string("CAN: ppoll failed: ") + std::strerror(errno));
    std::vector<bool> readable(fds.size(), false);
    for (size_t i = 0; i < pfds.size(); ++i) {
      readable[i] = (pfds[i].revents & (POLLIN | POLLERR)) != 0;
    }
    return readable;
  }
}

BusErrorInfo decodeErrorFrame(const struct can_frame& frame) {
  BusErrorInfo info;
  info.error_class = frame.can_id & CAN_ERR_MASK;
  std::string d;
  auto add = [&d](const std::string& s) { d += (d.empty() ? "" : "; ") + s; };
  const uint32_t c = info.error_class;
  if (c & CAN_ERR_TX_TIMEOUT) add("tx timeout");
  if (c & CAN_ERR_LOSTARB) add("lost arbitration at bit " + std::to_string(frame.data[0]));
  if (c & CAN_ERR_CRTL) {
    const uint8_t s = frame.data[1];
    std::string what;
    if (s & CAN_ERR_CRTL_RX_OVERFLOW) what += " rx-overflow";
    if (s & CAN_ERR_CRTL_TX_OVERFLOW) what += " tx-overflow";
    if (s & CAN_ERR_CRTL_RX_WARNING) what += " rx-warning";
    if (s & CAN_ERR_CRTL_TX_WARNING) what += " tx-warning";
    if (s & CAN_ERR_CRTL_RX_PASSIVE) what += " rx-error-passive";
    if (s & CAN_ERR_CRTL_TX_PASSIVE) what += " tx-error-passive";
    if (s & CAN_ERR_CRTL_ACTIVE) what += " back-to-error-active";
    info.warning = (s & (CAN_ERR_CRTL_RX_WARNING | CAN_ERR_CRTL_TX_WARNING)) != 0;
    info.error_passive = (s & (CAN_ERR_CRTL_RX_PASSIVE | CAN_ERR_CRTL_TX_PASSIVE)) != 0;
    add("controller:" + (what.empty() ? std::string(" unspecified") : what));
  }
  if (c & CAN_ERR_PROT) add("protocol violation (type byte " + std::to_string(frame.data[2]) + ", location " + std::to_string(frame.data[3]) + ")");
  if (c & CAN_ERR_TRX) add("transceiver");
  if (c & CAN_ERR_ACK) add("no ack on transmission");
  if (c & CAN_ERR_BUSOFF) {
    info.bus_off = true;
    add("bus-off");
  }
  if (c & CAN_ERR_BUSERROR) add("bus error");
  if (c & CAN_ERR_RESTARTED) add("controller restarted");
  info.description = d.empty() ? "error frame without class bits" : d;
  return info;
}

}  // namespace can
}  // namespace jump
