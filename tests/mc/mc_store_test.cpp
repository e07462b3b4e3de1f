// The packed state store: what goes in comes out, equal states are stored once, and widening
// (a value that no longer fits its word's width) keeps every state stored so far intact.
#include <gtest/gtest.h>

#include <map>
#include <random>

#include "pdbt/checker/mc_store.hpp"

namespace pdbt::checker {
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

}  // namespace
}  // namespace pdbt::checker
