#pragma once
// Graph pre-computation (as in PRISM / Storm): the states whose probability of hitting a
// target is 0 or 1, found on the graph alone, so that the numerical solvers see only the
// others. A transition hits the target when its labels have `target` bit; an end of the run
// (kEnd) that does not hit it counts as never hitting it. For a DTMC min and max coincide.
#include <cstdint>
#include <vector>

#include "pdbt/prob/chain.hpp"

namespace pdbt::prob {

using StateSet = std::vector<char>;  // per state, 1 = member

/// Pmax = 0: no choice sequence reaches the target (Prob0A; Prob0 of a DTMC).
StateSet prob0_max(const Chain& chain, std::uint32_t target);
/// Pmin = 0: some scheduler avoids the target for ever (Prob0E).
StateSet prob0_min(const Chain& chain, std::uint32_t target);
/// Pmax = 1: some scheduler hits the target almost surely (Prob1E).
StateSet prob1_max(const Chain& chain, std::uint32_t target);
/// Pmin = 1: every scheduler hits the target almost surely (Prob1A; Prob1 of a DTMC).
StateSet prob1_min(const Chain& chain, std::uint32_t target);

/// The source state of every choice.
std::vector<int> choice_sources(const Chain& chain);

}  // namespace pdbt::prob
