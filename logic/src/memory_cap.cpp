// The resident-memory cap (memory_cap.hpp).
#include "pdbt/logic/memory_cap.hpp"

#include <unistd.h>

#include <fstream>

namespace pdbt::logic {

std::uint64_t resident_bytes() {
  std::ifstream statm("/proc/self/statm");
  std::uint64_t size = 0, resident = 0;
  if (!(statm >> size >> resident)) return 0;
  return resident * static_cast<std::uint64_t>(sysconf(_SC_PAGESIZE));
}

std::string MemoryCap::exceeded() {
  if (max_mb_ == 0 || calls_++ % 64 != 0) return "";
  const std::uint64_t bytes = resident_bytes();
  if (bytes <= max_mb_ * 1024 * 1024) return "";
  return "stopped at " + std::to_string(bytes >> 20) + " MB of memory (--max-memory " +
         std::to_string(max_mb_) + ")";
}

}  // namespace pdbt::logic
