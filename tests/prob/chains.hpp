#pragma once
// Hand-built chains for the graph and solver tests: per state, per choice, its edges.
#include <vector>

#include "pdbt/prob/chain.hpp"

namespace pdbt::prob::test {

inline constexpr std::uint32_t kGoal = 1;

using Choice = std::vector<Edge>;
inline Chain chain_of(const std::vector<std::vector<Choice>>& states) {
  Chain chain;
  for (const auto& choices : states) {
    for (const auto& c : choices) chain.add_choice(c);
    chain.end_state();
  }
  return chain;
}
inline Edge to(int target, double p) {
  return {p, target, 0};
}
inline Edge hit(double p) {
  return {p, kEnd, kGoal};
}
inline Edge end(double p) {
  return {p, kEnd, 0};
}

}  // namespace pdbt::prob::test
