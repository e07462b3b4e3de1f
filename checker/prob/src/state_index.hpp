#pragma once
// States of the probabilistic model, kept flat (words per state) and numbered in the order
// they are first seen.
#include <cstdint>
#include <functional>
#include <string_view>
#include <unordered_set>
#include <vector>

namespace pdbt::prob::detail {

class StateIndex {
 public:
  explicit StateIndex(int words)
      : words_(static_cast<std::size_t>(words)), set_(0, Hash{this}, Eq{this}) {}
  /// The number of `state` (words() words), added when new.
  int intern(const std::int32_t* state) {
    flat_.insert(flat_.end(), state, state + words_);
    const auto [it, added] = set_.insert(count_);
    if (!added) {
      flat_.resize(flat_.size() - words_);
      return *it;
    }
    return count_++;
  }
  int size() const { return count_; }
  const std::int32_t* state(int s) const {
    return flat_.data() + static_cast<std::size_t>(s) * words_;
  }
  std::vector<std::int32_t>& flat() { return flat_; }

 private:
  struct Hash {
    const StateIndex* index;
    std::size_t operator()(int s) const {
      const auto* w = index->state(s);
      return std::hash<std::string_view>()(
          std::string_view(reinterpret_cast<const char*>(w), index->words_ * sizeof(std::int32_t)));
    }
  };
  struct Eq {
    const StateIndex* index;
    bool operator()(int a, int b) const {
      const auto *x = index->state(a), *y = index->state(b);
      return std::equal(x, x + index->words_, y);
    }
  };
  std::size_t words_;
  std::vector<std::int32_t> flat_;
  int count_ = 0;
  std::unordered_set<int, Hash, Eq> set_;
};

}  // namespace pdbt::prob::detail
