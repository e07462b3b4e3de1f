#pragma once
// The success/failure thresholds of Parallel and ParallelAll, as BehaviorTree.CPP reads them:
// a non-negative count is taken as is; a negative one counts from the number of children
// (-1 = all children, -2 = all but one, ...), never below zero. The executor and the symbolic
// encoder of the model checker both use this, so the two cannot disagree on it.
#include <algorithm>

namespace pdbt::bt {

constexpr int parallel_threshold(int raw, int child_count) {
  return raw < 0 ? std::max(child_count + raw + 1, 0) : raw;
}

}  // namespace pdbt::bt
