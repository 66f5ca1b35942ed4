#include "jump_ctrl/command_auth.h"

#include <fcntl.h>
#include <sodium.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <stdexcept>

namespace jump::fsm::auth {
namespace {

static_assert(crypto_auth_hmacsha256_BYTES == kMacBytes, "HMAC-SHA-256 tag size");
static_assert(crypto_auth_hmacsha256_KEYBYTES == kKeyBytes, "HMAC-SHA-256 key size");

// libsodium asks for sodium_init() before any other call; it is idempotent, thread-safe and cheap after the
// first.
void initSodium() {
  if (sodium_init() < 0) throw std::runtime_error("libsodium cannot be initialised");
}

class Writer {
 public:
  explicit Writer(Canonical* c) : c_(c) { c_->size = 0; }
  void tag(const char* t) {
    const size_t n = std::strlen(t) + 1;  // with its zero byte
    raw(reinterpret_cast<const uint8_t*>(t), n);
  }
  void u64(uint64_t v) {
    uint8_t b[8];
    for (int i = 0; i < 8; ++i) b[i] = static_cast<uint8_t>(v >> (56 - 8 * i));
    raw(b, 8);
  }
  void i64(int64_t v) { u64(static_cast<uint64_t>(v)); }
  void i32(int32_t v) {
    const uint32_t u = static_cast<uint32_t>(v);
    const uint8_t b[4] = {static_cast<uint8_t>(u >> 24), static_cast<uint8_t>(u >> 16), static_cast<uint8_t>(u >> 8),
                          static_cast<uint8_t>(u)};
    raw(b, 4);
  }
  void f64(double v) {
    uint64_t bits;
    std::memcpy(&bits, &v, sizeof bits);
    u64(bits);
  }

 private:
  void raw(const uint8_t* p, size_t n) {
    // The encodings are fixed-size and far below the buffer: overflowing it is a programming error.
    if (c_->size + n > c_->bytes.size()) throw std::logic_error("canonical encoding exceeds its buffer");
    std::memcpy(c_->bytes.data() + c_->size, p, n);
    c_->size += n;
  }
  Canonical* c_;
};

bool allZero(const uint8_t* p, size_t n) {
  uint8_t acc = 0;
  for (size_t i = 0; i < n; ++i) acc |= p[i];
  return acc == 0;
}

int hexValue(char c) {
  if (c >= '0' && c <= '9') return c - '0';
  if (c >= 'a' && c <= 'f') return c - 'a' + 10;
  if (c >= 'A' && c <= 'F') return c - 'A' + 10;
  return -1;
}

std::string octal(mode_t m) {
  char b[8];
  std::snprintf(b, sizeof b, "%04o", static_cast<unsigned>(m & 07777));
  return b;
}

}  // namespace

Canonical canonicalBytes(const fsm_command_lcmt& m) {
  Canonical c;
  Writer w(&c);
  w.tag("fsm_command_lcmt/v1");
  w.i64(m.timestamp_us);
  w.i32(m.sequence);
  w.i32(m.control_mode);
  w.f64(m.arm_duration);
  return c;
}

Canonical canonicalBytes(const jump_command_lcmt& m) {
  Canonical c;
  Writer w(&c);
  w.tag("jump_command_lcmt/v2");
  w.i64(m.timestamp_us);
  w.i32(m.sequence);
  w.i32(m.family);
  for (double v : m.target_position) w.f64(v);
  for (double v : m.target_rpy) w.f64(v);
  w.f64(m.landing_surface_start);
  w.i32(m.num_obstacles);
  for (int32_t v : m.obstacle_kind) w.i32(v);
  for (double v : m.obstacle_start) w.f64(v);
  for (double v : m.obstacle_end) w.f64(v);
  for (double v : m.obstacle_height) w.f64(v);
  w.i32(m.online);
  return c;
}

Mac computeMac(const Key& key, const Canonical& c) {
  Mac mac;
  crypto_auth_hmacsha256(mac.data(), c.bytes.data(), c.size, key.data());
  return mac;
}

void sign(const Key& key, fsm_command_lcmt* m) {
  initSodium();
  const Mac mac = computeMac(key, canonicalBytes(*m));
  std::memcpy(m->mac, mac.data(), kMacBytes);
}

void sign(const Key& key, jump_command_lcmt* m) {
  initSodium();
  const Mac mac = computeMac(key, canonicalBytes(*m));
  std::memcpy(m->mac, mac.data(), kMacBytes);
}

const char* verdictName(Verdict v) {
  switch (v) {
    case Verdict::kAccepted: return "accepted";
    case Verdict::kMissingMac: return "missing MAC";
    case Verdict::kBadMac: return "bad MAC";
    case Verdict::kStaleTimestamp: return "timestamp outside window";
    case Verdict::kReplayed: return "replayed";
  }
  return "unknown";
}

CommandVerifier::CommandVerifier(const Key& key, double timestamp_window_s)
    : key_(key), window_us_(static_cast<int64_t>(timestamp_window_s * 1e6)) {
  if (!(timestamp_window_s > 0)) throw std::invalid_argument("timestamp window must be positive");
  initSodium();
}

Verdict CommandVerifier::authentic(const Canonical& c, const uint8_t* mac, int64_t timestamp_us,
                                   int64_t now_us) const {
  if (allZero(mac, kMacBytes)) return Verdict::kMissingMac;
  // Constant time: the comparison does not tell a forger how many leading bytes were right.
  if (crypto_auth_hmacsha256_verify(mac, c.bytes.data(), c.size, key_.data()) != 0) return Verdict::kBadMac;
  // Written so that no subtraction can overflow whatever timestamp a (key-holding) sender chose.
  if (timestamp_us < now_us - window_us_ || timestamp_us > now_us + window_us_) return Verdict::kStaleTimestamp;
  return Verdict::kAccepted;
}

Verdict CommandVerifier::check(const fsm_command_lcmt& m, int64_t now_us, bool is_stop) {
  const Verdict v = authentic(canonicalBytes(m), m.mac, m.timestamp_us, now_us);
  if (v != Verdict::kAccepted) return v;
  const bool newer_sequence = !have_fsm_ || m.sequence > last_fsm_sequence_;
  if (newer_sequence) {
    have_fsm_ = true;
    last_fsm_sequence_ = m.sequence;
  } else if (!is_stop || (have_stop_ && m.timestamp_us <= last_stop_timestamp_us_)) {
    return Verdict::kReplayed;
  }
  if (is_stop) {
    have_stop_ = true;
    last_stop_timestamp_us_ = std::max(last_stop_timestamp_us_, m.timestamp_us);
  }
  return Verdict::kAccepted;
}

Verdict CommandVerifier::check(const jump_command_lcmt& m, int64_t now_us) {
  const Verdict v = authentic(canonicalBytes(m), m.mac, m.timestamp_us, now_us);
  if (v != Verdict::kAccepted) return v;
  if (have_jump_ && m.sequence <= last_jump_sequence_) return Verdict::kReplayed;
  have_jump_ = true;
  last_jump_sequence_ = m.sequence;
  return Verdict::kAccepted;
}

Key loadKeyFile(const std::string& path) {
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) throw std::runtime_error("key file " + path + ": " + std::strerror(errno));
  struct Closer {
    int fd;
    ~Closer() { ::close(fd); }
  } closer{fd};
  // fstat on the opened file: the mode checked is that of the bytes read, not of whatever the path names later.
  struct stat st {};
  if (::fstat(fd, &st) != 0) throw std::runtime_error("key file " + path + ": " + std::strerror(errno));
  if (!S_ISREG(st.st_mode)) throw std::runtime_error("key file " + path + " is not a regular file");
  if (st.st_mode & (S_IRWXG | S_IRWXO))
    throw std::runtime_error("key file " + path + " has mode " + octal(st.st_mode) +
                             ": group or others may use it (chmod 600 " + path + ")");
  char text[2 * kKeyBytes + 2];
  const ssize_t n = ::read(fd, text, sizeof text);
  if (n < 0) throw std::runtime_error("key file " + path + ": " + std::strerror(errno));
  const bool newline = n == static_cast<ssize_t>(2 * kKeyBytes + 1) && text[2 * kKeyBytes] == '\n';
  if (n != static_cast<ssize_t>(2 * kKeyBytes) && !newline)
    throw std::runtime_error("key file " + path + " must hold 64 hex characters (" + std::to_string(kKeyBytes) +
                             " bytes) and at most a final newline, not " + std::to_string(n) + " bytes");
  Key key;
  for (size_t i = 0; i < kKeyBytes; ++i) {
    const int hi = hexValue(text[2 * i]), lo = hexValue(text[2 * i + 1]);
    if (hi < 0 || lo < 0) throw std::runtime_error("key file " + path + " holds a character that is not hex");
    key[i] = static_cast<uint8_t>(hi << 4 | lo);
  }
  sodium_memzero(text, sizeof text);
  return key;
}

void writeNewKeyFile(const std::string& path) {
  initSodium();
  Key key;
  randombytes_buf(key.data(), key.size());
  char text[2 * kKeyBytes + 2];
  sodium_bin2hex(text, 2 * kKeyBytes + 1, key.data(), key.size());
  text[2 * kKeyBytes] = '\n';
  sodium_memzero(key.data(), key.size());
  // O_EXCL: a typo must not silently replace the key the robot uses; mode 0600 from the start (no window in
  // which the file exists with wider permissions), fchmod in case the umask narrowed it further.
  const int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0600);
  if (fd < 0) throw std::runtime_error("cannot create key file " + path + ": " + std::strerror(errno));
  const bool ok = ::fchmod(fd, 0600) == 0 &&
                  ::write(fd, text, 2 * kKeyBytes + 1) == static_cast<ssize_t>(2 * kKeyBytes + 1) &&
                  ::fsync(fd) == 0;
  const int err = errno;
  ::close(fd);
  sodium_memzero(text, sizeof text);
  if (!ok) {
    ::unlink(path.c_str());
    throw std::runtime_error("cannot write key file " + path + ": " + std::strerror(err));
  }
}

}  // namespace jump::fsm::auth
