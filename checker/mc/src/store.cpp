// Packed, hashed state store (mc_store.hpp).
#include "pdbt/mc/store.hpp"

#include <algorithm>
#include <bit>
#include <cstring>

namespace pdbt::mc {

namespace {
std::uint32_t zigzag(std::int32_t v) {
  return (static_cast<std::uint32_t>(v) << 1) ^ static_cast<std::uint32_t>(v >> 31);
}
std::int32_t unzigzag(std::uint32_t u) {
  return static_cast<std::int32_t>((u >> 1) ^ (~(u & 1) + 1));
}
int width_of(std::uint32_t u) {
  return 32 - std::countl_zero(u);  // 0 for 0: a word that stays 0 costs no bit
}

std::uint64_t mix(std::uint64_t h) {
  h ^= h >> 33;
  h *= 0xff51afd7ed558ccdull;
  h ^= h >> 33;
  h *= 0xc4ceb9fe1a85ec53ull;
  h ^= h >> 33;
  return h;
}

std::uint32_t read_bits(const std::uint64_t* p, int offset, int width) {
  int word = offset >> 6, shift = offset & 63;
  std::uint64_t v = p[word] >> shift;
  if (shift + width > 64) v |= p[word + 1] << (64 - shift);
  return static_cast<std::uint32_t>(v & ((std::uint64_t{1} << width) - 1));
}
}  // namespace

StateStore::StateStore(int words, const std::vector<int>& initial_widths) : words_(words) {
  std::vector<int> widths(static_cast<std::size_t>(words), 0);
  for (std::size_t i = 0; i < widths.size() && i < initial_widths.size(); ++i)
    widths[i] = std::clamp(initial_widths[i], 0, 32);
  relayout(widths);
  table_.assign(1024, kNone);
  mask_ = table_.size() - 1;
}

std::size_t StateStore::bytes() const {
  return arena_.capacity() * sizeof(std::uint64_t) + parents_.capacity() * sizeof(std::uint32_t) +
         table_.capacity() * sizeof(std::uint32_t);
}

bool StateStore::pack(const std::vector<std::int32_t>& state, std::uint64_t* out) const {
  // One sequential stream, LSB first (word i at offsets_[i]): no per-word offset arithmetic
  // or straddle branch, and the fit check rides along.
  std::uint64_t acc = 0, overflow = 0;
  int fill = 0;
  std::size_t o = 0;
  const std::int32_t* words = state.data();
  const int* widths = widths_.data();
  for (int i = 0; i < words_; ++i) {
    const int width = widths[i];
    const std::uint64_t u = zigzag(words[i]);
    overflow |= u >> width;
    acc |= u << fill;
    fill += width;
    if (fill >= 64) {
      out[o++] = acc;
      fill -= 64;
      acc = u >> (width - fill);  // the bits that did not fit (0 when none)
      if (fill == 0) acc = 0;
    }
  }
  if (fill > 0) out[o++] = acc;
  while (o < static_cast<std::size_t>(stride_)) out[o++] = 0;
  return overflow == 0;
}

std::uint64_t StateStore::hash(const std::uint64_t* packed) const {
  std::uint64_t h = 0x9e3779b97f4a7c15ull;
  for (int i = 0; i < stride_; ++i) h = mix(h ^ packed[i]) + static_cast<std::uint64_t>(i);
  return h;
}

void StateStore::get(std::uint32_t index, std::vector<std::int32_t>& out) const {
  out.resize(static_cast<std::size_t>(words_));
  const std::uint64_t* p = arena_.data() + std::size_t(index) * std::size_t(stride_);
  for (int i = 0; i < words_; ++i) {
    if (widths_[static_cast<std::size_t>(i)] == 0) {
      out[static_cast<std::size_t>(i)] = 0;
      continue;
    }
    out[static_cast<std::size_t>(i)] = unzigzag(
        read_bits(p, offsets_[static_cast<std::size_t>(i)], widths_[static_cast<std::size_t>(i)]));
  }
}

bool StateStore::widen_for(const std::vector<std::int32_t>& state) {
  // Fast path: every word fits (the common case once the first states are in).
  int i = 0;
  while (i < words_ && (std::uint64_t{zigzag(state[static_cast<std::size_t>(i)])} >>
                        widths_[static_cast<std::size_t>(i)]) == 0)
    ++i;
  if (i == words_) return false;
  std::vector<int> widths = widths_;
  bool wider = false;
  for (; i < words_; ++i) {
    int need = width_of(zigzag(state[static_cast<std::size_t>(i)]));
    if (need > widths[static_cast<std::size_t>(i)]) {
      // Grow with headroom so that a counter climbing 1, 2, 3, ... does not repack each time.
      widths[static_cast<std::size_t>(i)] = std::min(32, need + 1);
      wider = true;
    }
  }
  if (wider) relayout(widths);
  return wider;
}

void StateStore::relayout(const std::vector<int>& widths) {
  // Unpack everything with the old layout, then re-pack with the new one.
  std::vector<std::vector<std::int32_t>> old;
  old.reserve(parents_.size());
  for (std::uint32_t s = 0; s < size(); ++s) {
    old.emplace_back();
    get(s, old.back());
  }
  widths_ = widths;
  offsets_.assign(static_cast<std::size_t>(words_), 0);
  total_bits_ = 0;
  for (int i = 0; i < words_; ++i) {
    offsets_[static_cast<std::size_t>(i)] = total_bits_;
    total_bits_ += widths_[static_cast<std::size_t>(i)];
  }
  stride_ = std::max(1, (total_bits_ + 63) / 64);
  scratch_.assign(static_cast<std::size_t>(stride_), 0);
  arena_.assign(old.size() * static_cast<std::size_t>(stride_), 0);
  for (std::size_t s = 0; s < old.size(); ++s)
    pack(old[s], arena_.data() + s * std::size_t(stride_));
  if (!old.empty()) ++repacks_;
  if (!table_.empty()) {
    std::fill(table_.begin(), table_.end(), kNone);
    for (std::uint32_t s = 0; s < size(); ++s) {
      const std::uint64_t* p = arena_.data() + std::size_t(s) * std::size_t(stride_);
      table_[find_slot(p, hash(p))] = s;
    }
  }
}

std::uint32_t StateStore::find_slot(const std::uint64_t* packed, std::uint64_t h) const {
  std::uint64_t slot = h & mask_;
  const std::size_t bytes = static_cast<std::size_t>(stride_) * sizeof(std::uint64_t);
  while (true) {
    std::uint32_t at = table_[slot];
    if (at == kNone) return static_cast<std::uint32_t>(slot);
    if (std::memcmp(arena_.data() + std::size_t(at) * std::size_t(stride_), packed, bytes) == 0) {
      return static_cast<std::uint32_t>(slot);
    }
    slot = (slot + 1) & mask_;
  }
}

void StateStore::grow_table() {
  table_.assign(table_.size() * 2, kNone);
  mask_ = table_.size() - 1;
  for (std::uint32_t s = 0; s < size(); ++s) {
    const std::uint64_t* p = arena_.data() + std::size_t(s) * std::size_t(stride_);
    table_[find_slot(p, hash(p))] = s;
  }
}

std::pair<std::uint32_t, bool> StateStore::insert(const std::vector<std::int32_t>& state,
                                                  std::uint32_t parent) {
  if (!pack(state, scratch_.data())) {
    widen_for(state);
    pack(state, scratch_.data());
  }
  std::uint32_t slot = find_slot(scratch_.data(), hash(scratch_.data()));
  if (table_[slot] != kNone) return {table_[slot], false};
  std::uint32_t index = size();
  arena_.insert(arena_.end(), scratch_.begin(), scratch_.end());
  parents_.push_back(parent);
  table_[slot] = index;
  if (std::uint64_t(size()) * 2 > table_.size()) grow_table();
  return {index, true};
}

}  // namespace pdbt::mc
