// Prob0 / Prob1 graph pre-computation on hand-built chains.
#include <gtest/gtest.h>

#include "chains.hpp"
#include "pdbt/prob/graph.hpp"

namespace pdbt::prob::test {
namespace {

StateSet set(std::initializer_list<int> members, std::size_t n) {
  StateSet s(n, 0);
  for (int m : members) s[static_cast<std::size_t>(m)] = 1;
  return s;
}

TEST(Prob0, StatesThatCannotHitTheTargetHaveProbabilityZero) {
  // 0 -> 1 (hits with 1/2, else ends) | 2 (self-loop only) ; 3 ends.
  const Chain c =
      chain_of({{{to(1, 0.5), to(2, 0.5)}}, {{hit(0.5), end(0.5)}}, {{to(2, 1)}}, {{end(1)}}});
  EXPECT_EQ(prob0_max(c, kGoal), set({2, 3}, 4));
  EXPECT_EQ(prob0_min(c, kGoal), set({2, 3}, 4));
}

TEST(Prob1, ADtmcStateHitsAlmostSurelyWhenItCannotEscape) {
  // 0 loops with 1/2 and hits with 1/2: P = 1 despite the loop. 1 may end: P < 1.
  const Chain c = chain_of({{{to(0, 0.5), hit(0.5)}}, {{to(0, 0.5), end(0.5)}}, {{to(2, 1)}}});
  EXPECT_EQ(prob1_min(c, kGoal), set({0}, 3));
  EXPECT_EQ(prob1_max(c, kGoal), set({0}, 3));
}

TEST(Prob1, ASelfLoopOnlyStateIsZeroNotOne) {
  const Chain c = chain_of({{{to(0, 1)}}});
  EXPECT_EQ(prob0_max(c, kGoal), set({0}, 1));
  EXPECT_EQ(prob1_min(c, kGoal), set({}, 1));
}

TEST(Prob0E, AMdpStateThatCanStayAwayForEverHasMinimumZero) {
  // State 0: choice a loops on itself, choice b hits. Pmin = 0, Pmax = 1.
  const Chain c = chain_of({{{to(0, 1)}, {hit(1)}}});
  EXPECT_EQ(prob0_min(c, kGoal), set({0}, 1));
  EXPECT_EQ(prob0_max(c, kGoal), set({}, 1));
  EXPECT_EQ(prob1_max(c, kGoal), set({0}, 1));
  EXPECT_EQ(prob1_min(c, kGoal), set({}, 1));
}

TEST(Prob1E, RequiresAChoiceThatNeverRisksEnding) {
  // State 0: a -> {hit 1/2, end 1/2}; b -> state 1. State 1: hits surely. So Pmax(0) = 1.
  // State 2: only a risky choice: Pmax < 1.
  const Chain c = chain_of(
      {{{hit(0.5), end(0.5)}, {to(1, 1)}}, {{hit(1)}}, {{hit(0.5), to(2, 0.25), end(0.25)}}});
  EXPECT_EQ(prob1_max(c, kGoal), set({0, 1}, 3));
  EXPECT_EQ(prob1_min(c, kGoal), set({1}, 3));
}

TEST(Prob1A, AStateThatCanReachAnAvoidingLoopIsNotOne) {
  // 0 -> 1 or hit (1/2 each); 1 has a choice looping for ever and one hitting.
  const Chain c = chain_of({{{to(1, 0.5), hit(0.5)}}, {{to(1, 1)}, {hit(1)}}});
  EXPECT_EQ(prob0_min(c, kGoal), set({1}, 2));
  EXPECT_EQ(prob1_min(c, kGoal), set({}, 2));
  EXPECT_EQ(prob1_max(c, kGoal), set({0, 1}, 2));
}

}  // namespace
}  // namespace pdbt::prob::test
