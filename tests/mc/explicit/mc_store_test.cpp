// The packed state store: what goes in comes out, equal states are stored once, and widening
// (a value that no longer fits its word's width) keeps every state stored so far intact.
#include <gtest/gtest.h>

#include <algorithm>
#include <map>
#include <random>

#include "pdbt/mc/store.hpp"

namespace pdbt::mc {
namespace {

TEST(StateStore, RoundTripsAndDeduplicatesRandomStatesWhileWidening) {
  std::mt19937 rng(7);
  const int words = 150;  // several 64-bit lanes, values straddling lane boundaries
  StateStore store(words);
  std::map<std::vector<std::int32_t>, std::uint32_t> reference;
  std::vector<std::int32_t> state(words), out;
  for (int round = 0; round < 4000; ++round) {
    // Mostly small values; now and then a large or negative one forces a wider layout.
    for (auto& w : state) {
      const unsigned r = rng() % 100;
      w = r < 80   ? static_cast<std::int32_t>(rng() % 4)
          : r < 95 ? -static_cast<std::int32_t>(rng() % 300)
                   : static_cast<std::int32_t>(rng());
    }
    if (round % 3 == 0 && !reference.empty()) state = reference.begin()->first;  // a duplicate
    auto [index, inserted] = store.insert(state, StateStore::kNone);
    auto [it, fresh] = reference.emplace(state, index);
    EXPECT_EQ(inserted, fresh);
    EXPECT_EQ(index, it->second);
  }
  EXPECT_GT(store.repacks(), 0);
  ASSERT_EQ(store.size(), reference.size());
  for (const auto& [expected, index] : reference) {
    store.get(index, out);
    ASSERT_EQ(out, expected) << "state " << index;
  }
}

TEST(StateStore, WordsThatStayZeroCostNoBits) {
  StateStore store(40);
  std::vector<std::int32_t> state(40, 0);
  state[3] = 1;
  store.insert(state, StateStore::kNone);
  state[3] = 0;
  store.insert(state, 0);
  EXPECT_EQ(store.bits_per_state(), 3);  // word 3 only: zig-zag 1 = 2 (2 bits) + 1 of headroom
  EXPECT_EQ(store.size(), 2u);
  EXPECT_EQ(store.parent(1), 0u);
}

TEST(StateStore, InitialWidthsHoldTheirValuesWithoutRepackingAndStillWiden) {
  // Words 0..9 reserved 3 bits (values -3..3 in zig-zag); words 10..11 start at 0 bits.
  std::vector<int> widths(12, 0);
  std::fill(widths.begin(), widths.begin() + 10, 3);
  StateStore store(12, widths);
  EXPECT_EQ(store.bits_per_state(), 30);
  std::vector<std::int32_t> state(12, 0), out;
  std::vector<std::vector<std::int32_t>> inserted{state};
  store.insert(state, StateStore::kNone);
  for (std::int32_t v = 1; v <= 3; ++v) {
    for (int w = 0; w < 10; ++w) {
      state[static_cast<std::size_t>(w)] = v;
      ASSERT_TRUE(store.insert(state, StateStore::kNone).second);
      inserted.push_back(state);
    }
  }
  EXPECT_EQ(store.repacks(), 0);
  state[3] = 4;    // one past the reserved range
  state[11] = -7;  // a word without a reservation
  ASSERT_TRUE(store.insert(state, StateStore::kNone).second);
  inserted.push_back(state);
  EXPECT_GT(store.repacks(), 0);
  for (std::uint32_t i = 0; i < store.size(); ++i) {
    store.get(i, out);
    EXPECT_EQ(out, inserted[i]) << "state " << i;
  }
}

}  // namespace
}  // namespace pdbt::mc
