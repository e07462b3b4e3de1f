// Tick states already continued (branch_table.hpp).
#include "branch_table.hpp"

#include <algorithm>
#include <cstring>

#include "pdbt/bt/executor.hpp"

namespace pdbt::bt::detail {
namespace {
// Four independent multiply lanes over 64-bit chunks (keys are hundreds of words long).
std::uint64_t hash_key(const std::vector<std::int32_t>& key) {
  std::uint64_t lane[4] = {1, 2, 3, 4};
  const auto* bytes = reinterpret_cast<const unsigned char*>(key.data());
  const std::size_t chunks = key.size() / 2;
  for (std::size_t c = 0; c < chunks; ++c) {
    std::uint64_t w;
    std::memcpy(&w, bytes + 8 * c, 8);
    lane[c & 3] = (lane[c & 3] ^ w) * 0x9e3779b97f4a7c15ull;
  }
  if (key.size() & 1) lane[0] ^= static_cast<std::uint32_t>(key.back());
  std::uint64_t h = lane[0] ^ (lane[1] >> 17) ^ (lane[2] << 13) ^ (lane[3] >> 31) ^ key.size();
  h = (h ^ (h >> 29)) * 0xbf58476d1ce4e5b9ull;
  return h ^ (h >> 32);
}
}  // namespace

bool BranchTable::equal(const Entry& e, const std::vector<std::int32_t>& key) const {
  return e.size == key.size() &&
         std::equal(key.begin(), key.end(), arena_.begin() + static_cast<std::ptrdiff_t>(e.offset));
}

void BranchTable::grow() {
  table_.assign(std::max<std::size_t>(1024, 2 * table_.size()), 0);
  const std::size_t mask = table_.size() - 1;
  for (std::size_t i = 0; i < entries_.size(); ++i) {
    std::size_t slot = entries_[i].hash & mask;
    while (table_[slot] != 0) slot = (slot + 1) & mask;
    table_[slot] = i + 1;
  }
}

bool BranchTable::merge_or_open(const std::vector<std::int32_t>& key, int returns) {
  if (2 * (entries_.size() + 1) > table_.size()) grow();
  const std::uint64_t h = hash_key(key);
  const std::size_t mask = table_.size() - 1;
  std::size_t slot = h & mask;
  for (; table_[slot] != 0; slot = (slot + 1) & mask) {
    const Entry& e = entries_[table_[slot] - 1];
    if (e.hash != h || !equal(e, key)) continue;
    const long final_here = static_cast<long>(e.final_returns) - e.returns + returns;
    if (!e.closed || e.aborted || final_here > Executor::kMaxReturnsPerTick) return false;
    ended(static_cast<int>(final_here), false);
    return true;
  }
  if (arena_.size() + key.size() > max_words_) return false;
  table_[slot] = entries_.size() + 1;
  entries_.push_back({h, arena_.size(), key.size(), returns});
  arena_.insert(arena_.end(), key.begin(), key.end());
  open_.push_back({entries_.size() - 1, returns, false});
  return false;
}

void BranchTable::ended(int returns, bool aborted) {
  if (open_.empty()) return;
  open_.back().final_returns = std::max(open_.back().final_returns, returns);
  open_.back().aborted = open_.back().aborted || aborted;
}

void BranchTable::close_to(std::size_t count) {
  while (open_.size() > count) {
    const Open top = open_.back();
    open_.pop_back();
    Entry& e = entries_[top.entry];
    e.final_returns = top.final_returns;
    e.aborted = top.aborted;
    e.closed = true;
    ended(top.final_returns, top.aborted);  // the enclosing entry's continuations include these
  }
}

}  // namespace pdbt::bt::detail
