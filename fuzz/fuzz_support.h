#pragma once
// Helpers shared by the libFuzzer harnesses (docs/fuzzing.md).
#include <sys/mman.h>
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>

namespace jump::fuzz {

// The path-only loaders (every YAML config) read a file: the input goes into an anonymous memory file and the
// loader opens /proc/self/fd/N. Nothing touches the disk and runs never collide.
class MemoryFile {
 public:
  MemoryFile() : fd_(::memfd_create("jump_fuzz", 0)) {
    if (fd_ < 0) {
      std::perror("memfd_create");
      std::abort();
    }
    path_ = "/proc/self/fd/" + std::to_string(fd_);
  }
  ~MemoryFile() { ::close(fd_); }
  // Replaces the file's content with `data`; returns the path to open.
  const std::string& set(const uint8_t* data, size_t size) {
    if (::ftruncate(fd_, 0) != 0 || ::lseek(fd_, 0, SEEK_SET) != 0) std::abort();
    size_t done = 0;
    while (done < size) {
      const ssize_t n = ::write(fd_, data + done, size - done);
      if (n <= 0) std::abort();
      done += static_cast<size_t>(n);
    }
    return path_;
  }

 private:
  int fd_;
  std::string path_;
};

// Consumes the input front to back; reads past the end give zeros.
class Bytes {
 public:
  Bytes(const uint8_t* data, size_t size) : p_(data), n_(size) {}
  bool empty() const { return n_ == 0; }
  size_t left() const { return n_; }
  uint8_t u8() {
    if (n_ == 0) return 0;
    --n_;
    return *p_++;
  }
  template <typename T>
  T get() {
    T v{};
    uint8_t* d = reinterpret_cast<uint8_t*>(&v);
    for (size_t i = 0; i < sizeof(T); ++i) d[i] = u8();
    return v;
  }
  // Up to `n` bytes (fewer at the end).
  std::string take(size_t n) {
    if (n > n_) n = n_;
    std::string s(reinterpret_cast<const char*>(p_), n);
    p_ += n;
    n_ -= n;
    return s;
  }

 private:
  const uint8_t* p_;
  size_t n_;
};

}  // namespace jump::fuzz
