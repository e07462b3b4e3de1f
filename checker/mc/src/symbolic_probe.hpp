#pragma once
// The symbolic tick evaluated on concrete inputs: the cross-check that holds the Z3 encoding of
// a tick (used by `--engine bmc|kind`) to bt::Executor word for word.
//
// A probe encodes one tick of `tree` once, over free state words, facts and oracle variables.
// compare() fixes the state, the facts and the oracle's answers (in the order the executor
// asked them, as bt::for_each_successor reports them), and checks in Z3 that the symbolic
// successor, every node's return, executing(x), the next facts, the error flag, the numbers
// leaves set (and to which value) and every action's effective status equal what the executor
// and logic::Evaluator computed, and that no
// other value is possible (the encoding is a function of its inputs).
#include <memory>
#include <string>
#include <vector>

#include "pdbt/bt/executor.hpp"
#include "pdbt/bt/tree.hpp"
#include "pdbt/logic/policy_set.hpp"

namespace pdbt::mc {

class SymbolicTickProbe {
 public:
  SymbolicTickProbe(const bt::Tree& tree, const logic::PolicySet& policies);
  ~SymbolicTickProbe();
  SymbolicTickProbe(const SymbolicTickProbe&) = delete;
  SymbolicTickProbe& operator=(const SymbolicTickProbe&) = delete;

  /// Non-empty when the tree cannot be encoded (names the node kind).
  const std::string& unsupported() const;
  /// Tick mode once: the inner root ticks the encoding unrolls in one tick.
  int inner_ticks() const;

  /// Empty when the symbolic tick from `state` with `facts` and the oracle answers `choices`
  /// yields exactly `next`, `result` (returned, executing, next_facts, ok(), root, the `sets` of
  /// its SUCCESS events) and the
  /// evaluator's statuses; otherwise a description of the first difference.
  std::string compare(const bt::TreeState& state, const logic::Valuation& facts,
                      const std::vector<bt::OracleChoice>& choices, const bt::TreeState& next,
                      const bt::TickResult& result) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace pdbt::mc
