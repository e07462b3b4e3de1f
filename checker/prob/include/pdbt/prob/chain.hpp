#pragma once
// The probabilistic model as a choice-indexed sparse structure: per state its scheduler
// choices, per choice a distribution over successors. A state with one choice everywhere is a
// DTMC. Transitions carry labels: bit i says that the tick hits target i (a probabilistic
// property's event); a transition that ends the run goes to kEnd.
#include <cstddef>
#include <cstdint>
#include <vector>

namespace pdbt::prob {

inline constexpr int kEnd = -1;  // the run ended with this tick (absorbing, no label after it)
inline constexpr int kMaxTargets = 32;

struct Edge {
  double p = 0;
  int target = kEnd;         // successor state, or kEnd
  std::uint32_t labels = 0;  // bit i: this tick hits target i
  bool operator==(const Edge&) const = default;
};

struct Chain {
  std::vector<std::size_t> state_begin{0};   // choices of state s: [state_begin[s], [s+1])
  std::vector<std::size_t> choice_begin{0};  // edges of choice c: [choice_begin[c], [c+1])
  std::vector<Edge> edges;
  int initial = 0;

  std::size_t states() const { return state_begin.size() - 1; }
  std::size_t choices() const { return choice_begin.size() - 1; }
  /// Every state has exactly one choice.
  bool deterministic() const { return choices() == states(); }
  std::size_t first_choice(std::size_t s) const { return state_begin[s]; }
  std::size_t end_choice(std::size_t s) const { return state_begin[s + 1]; }
  const Edge* begin(std::size_t c) const { return edges.data() + choice_begin[c]; }
  const Edge* end(std::size_t c) const { return edges.data() + choice_begin[c + 1]; }

  /// Appends a choice to the state being built (states are built in order).
  void add_choice(const std::vector<Edge>& distribution);
  /// Closes the state being built.
  void end_state() { state_begin.push_back(choices()); }
};

}  // namespace pdbt::prob
