#pragma once
// A short text held in place (no heap): status reasons written from inside the control loop.
#include <array>
#include <cstring>
#include <string>

namespace jump::fsm {

template <size_t N>
class FixedString {
 public:
  void assign(const char* s) {
    const size_t n = s ? std::min(std::strlen(s), N - 1) : 0;
    if (n) std::memcpy(buf_.data(), s, n);
    buf_[n] = '\0';
  }
  void assign(const std::string& s) { assign(s.c_str()); }
  void clear() { buf_[0] = '\0'; }
  const char* c_str() const { return buf_.data(); }
  bool empty() const { return buf_[0] == '\0'; }

 private:
  std::array<char, N> buf_{};
};

}  // namespace jump::fsm
