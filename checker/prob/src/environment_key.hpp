#pragma once
// The key of a per-environment cache: an environment's (base valuation, open atoms) pair, and
// its hash. Private to prob/.
#include <cstdint>
#include <functional>
#include <utility>

namespace pdbt::prob::detail {

using EnvironmentKey = std::pair<std::uint64_t, std::uint64_t>;

struct EnvironmentKeyHash {
  std::size_t operator()(const EnvironmentKey& k) const {
    return std::hash<std::uint64_t>()(k.first * 0x9e3779b97f4a7c15ull ^ k.second);
  }
};

}  // namespace pdbt::prob::detail
