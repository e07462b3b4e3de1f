#pragma once
// A cap on the process's resident memory, for the commands whose record grows with the input
// (`pdbt run`, `pdbt sim --max-memory`): a run that would grow without bound stops with a
// reason instead of ending in bad_alloc.
#include <cstdint>
#include <string>

namespace pdbt::logic {

/// The process's resident memory in bytes (Linux: /proc/self/statm); 0 when it cannot be read.
std::uint64_t resident_bytes();

class MemoryCap {
 public:
  /// `max_mb` 0: no cap.
  explicit MemoryCap(std::uint64_t max_mb = 0) : max_mb_(max_mb) {}
  /// Empty while the process is within the cap, else "stopped at N MB of memory
  /// (--max-memory M)". Reading the memory costs a system call: it is read on every
  /// 64th call only (and on the first).
  std::string exceeded();

 private:
  std::uint64_t max_mb_;
  std::uint32_t calls_ = 0;
};

}  // namespace pdbt::logic
