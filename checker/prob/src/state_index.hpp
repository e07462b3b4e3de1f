#pragma once
// States of the probabilistic model, kept flat (words per state) and numbered in the order
// they are first seen.
#include <algorithm>
#include <cstdint>
#include <cstring>
#include <vector>

namespace pdbt::prob::detail {

class StateIndex {
 public:
  explicit StateIndex(int words) : words_(static_cast<std::size_t>(words)), table_(1024) {}
  /// The number of `state` (words() words), added when new. A state is hashed once and
  /// copied only when it is new (states are thousands of words long).
  int intern(const std::int32_t* state) {
    const std::uint64_t h = hash_words(state, words_);
    const std::size_t mask = table_.size() - 1;
    std::size_t slot = h & mask;
    for (; table_[slot].state >= 0; slot = (slot + 1) & mask) {
      const Entry& e = table_[slot];
      if (e.hash == h && std::equal(state, state + words_, this->state(e.state))) return e.state;
    }
    table_[slot] = {h, count_};
    flat_.insert(flat_.end(), state, state + words_);
    if (2 * static_cast<std::size_t>(++count_) > table_.size()) grow();
    return count_ - 1;
  }
  int size() const { return count_; }
  const std::int32_t* state(int s) const {
    return flat_.data() + static_cast<std::size_t>(s) * words_;
  }
  std::vector<std::int32_t>& flat() { return flat_; }

 private:
  struct Entry {
    std::uint64_t hash = 0;
    int state = -1;  // -1: free
  };
  // Four independent multiply-xor lanes over 64-bit chunks hash long states a few times
  // faster than a word-serial hash.
  static std::uint64_t hash_words(const std::int32_t* w, std::size_t n) {
    constexpr std::uint64_t k = 0x9e3779b97f4a7c15ull;
    std::uint64_t lane[4] = {1, 2, 3, 4};
    const auto* bytes = reinterpret_cast<const unsigned char*>(w);
    std::size_t c = 0;
    for (; 8 * c + 32 <= 4 * n; c += 4) {
      for (std::size_t j = 0; j < 4; ++j) {
        std::uint64_t chunk;
        std::memcpy(&chunk, bytes + 8 * (c + j), 8);
        lane[j] = (lane[j] ^ chunk) * k;
      }
    }
    for (std::size_t i = 2 * c; i < n; ++i)
      lane[0] = (lane[0] ^ static_cast<std::uint32_t>(w[i])) * k;
    std::uint64_t h = lane[0] ^ (lane[1] << 1 | lane[1] >> 63) ^ (lane[2] << 2 | lane[2] >> 62) ^
                      (lane[3] << 3 | lane[3] >> 61);
    h = (h ^ (h >> 29)) * 0xbf58476d1ce4e5b9ull;
    return h ^ (h >> 32);
  }
  void grow() {
    std::vector<Entry> old(table_.size() * 2);
    old.swap(table_);
    const std::size_t mask = table_.size() - 1;
    for (const Entry& e : old) {
      if (e.state < 0) continue;
      std::size_t slot = e.hash & mask;
      while (table_[slot].state >= 0) slot = (slot + 1) & mask;
      table_[slot] = e;
    }
  }

  std::size_t words_;
  std::vector<std::int32_t> flat_;
  int count_ = 0;
  std::vector<Entry> table_;  // open addressing, a power of two, at most half full
};

}  // namespace pdbt::prob::detail
