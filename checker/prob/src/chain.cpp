// The choice-indexed sparse structure (chain.hpp).
#include "pdbt/prob/chain.hpp"

namespace pdbt::prob {

void Chain::add_choice(const std::vector<Edge>& distribution) {
  edges.insert(edges.end(), distribution.begin(), distribution.end());
  choice_begin.push_back(edges.size());
}

}  // namespace pdbt::prob
