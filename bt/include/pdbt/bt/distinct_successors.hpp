#pragma once
// The distinct successors of one tick: for_each_successor (executor.hpp) without the answer
// sequences that repeat an earlier one's successor in all that the explicit engine looks at.
#include <functional>
#include <vector>

#include "pdbt/bt/executor.hpp"

namespace pdbt::bt {

/// What a caller of for_each_distinct_successor looks at in a successor besides the tree
/// state, root, tick error, executing and next facts: the last return of each `observed` node,
/// and whether each `watched` node returned in the tick.
struct DistinctBy {
  std::vector<int> observed;
  std::vector<int> watched;
};

/// As for_each_successor, but an answer sequence whose tick reaches a question in the same
/// state as an earlier sequence is not continued: same tree words, stack, pending effects,
/// executed actions and effects so far, and the same so far in what `by` names (everything the
/// rest of the tick reads, and what the caller looks at). Its successors would repeat the
/// earlier sequence's in the tree state, root, tick error, executing, next facts and what `by`
/// names; they differ at most in `choices`, the events, the halted / gated / executed lists,
/// the root's inner returns and the other nodes' returns. So every successor of
/// for_each_successor left out equals, in those respects, one visited before it (the visits
/// keep their order). For enumerations that need only these (the explicit engine); not for a
/// probabilistic model, which weighs every sequence.
std::size_t for_each_distinct_successor(
    const Executor& executor, const TreeState& state, const logic::Valuation* facts,
    const std::vector<logic::ActionStatus>* statuses, const DistinctBy& by,
    const std::function<bool(const TreeState&, const TickResult&,
                             const std::vector<OracleChoice>&)>& visit);

}  // namespace pdbt::bt
