#pragma once
// Authenticated LCM commands (docs/security.md): HMAC-SHA-256 (libsodium) over a canonical byte encoding of
// every field of fsm_command_lcmt / jump_command_lcmt except the mac itself, a timestamp window and a
// replay filter on the sequence number. Also the key file: 32 random bytes as 64 hex characters, readable by
// its owner only. No allocation on the verification path (it runs between control ticks).
#include <array>
#include <cstddef>
#include <cstdint>
#include <string>

#include "fsm_command_lcmt.hpp"
#include "jump_command_lcmt.hpp"

namespace jump::fsm::auth {

constexpr size_t kKeyBytes = 32;
constexpr size_t kMacBytes = 32;
using Key = std::array<uint8_t, kKeyBytes>;
using Mac = std::array<uint8_t, kMacBytes>;

// The bytes the MAC covers: a type tag ("fsm_command_lcmt/v1" or "jump_command_lcmt/v2", then a zero
// byte), then every field but mac in declaration order, big-endian (integers two's complement, doubles their
// IEEE-754 bits, arrays element by element).
struct Canonical {
  std::array<uint8_t, 256> bytes{};
  size_t size = 0;
};
Canonical canonicalBytes(const fsm_command_lcmt& m);
Canonical canonicalBytes(const jump_command_lcmt& m);

Mac computeMac(const Key& key, const Canonical& c);
// Writes the message's mac field.
void sign(const Key& key, fsm_command_lcmt* m);
void sign(const Key& key, jump_command_lcmt* m);

enum class Verdict { kAccepted, kMissingMac, kBadMac, kStaleTimestamp, kReplayed };
const char* verdictName(Verdict v);  // "accepted", "missing MAC", "bad MAC", "timestamp outside window", "replayed"

// Checks MAC, timestamp and freshness, in that order (a forged message never touches the replay state).
// Fresh = sequence greater than that of every command accepted on its channel before; a stop (damping,
// passive) may carry any sequence number (a restarted client must be able to stop the robot) but its
// timestamp must then be later than that of the last accepted stop. Accepting updates the replay state.
class CommandVerifier {
 public:
  CommandVerifier(const Key& key, double timestamp_window_s);
  Verdict check(const fsm_command_lcmt& m, int64_t now_us, bool is_stop);
  Verdict check(const jump_command_lcmt& m, int64_t now_us);
  double timestampWindow() const { return window_us_ * 1e-6; }

 private:
  Verdict authentic(const Canonical& c, const uint8_t* mac, int64_t timestamp_us, int64_t now_us) const;

  Key key_;
  int64_t window_us_;
  bool have_fsm_ = false, have_jump_ = false, have_stop_ = false;
  int32_t last_fsm_sequence_ = 0, last_jump_sequence_ = 0;
  int64_t last_stop_timestamp_us_ = 0;
};

// Reads a key file. Throws std::runtime_error naming the problem: missing, not a regular file, readable or
// writable by group or others (any of st_mode 077), not 64 hex characters (an optional final newline).
Key loadKeyFile(const std::string& path);
// Creates a new key file with mode 0600 from libsodium's CSPRNG; refuses to overwrite an existing file.
void writeNewKeyFile(const std::string& path);

}  // namespace jump::fsm::auth
