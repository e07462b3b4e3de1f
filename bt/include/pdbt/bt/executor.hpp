#pragma once
// The policy-gated tick executor: exact BT.CPP v4 semantics (docs/bt-semantics.md) over a Tree,
// with the run-time state kept apart from the description.
//
// CONTRACT (relied upon by the model checker, the simulation and the traces):
//  * TreeState is a flat value: `words` holds, in this order, the stored status of every node
//    (Tree::status_words words, a Status each), the memory of every node (child index,
//    counters, flags: Tree::memory_words words) and the blackboard (one word per Tree::keys
//    entry). Copy, compare and hash it as a vector of int32; nothing else is hidden anywhere:
//    the executor itself is stateless (const) and may be shared between threads.
//  * A tick is a pure function (state, input) -> (state', result). `tick()` updates the state in
//    place; `step()` copies. Given equal states, facts, statuses and oracle answers it computes
//    equal results: no clocks, no randomness, no global state.
//  * Everything the environment decides during a tick comes from the Oracle: the outcome of
//    every non-deterministic leaf (asked each time such a leaf is ticked, in tick order, with
//    the set it may choose from) and whether the gate of a Nav2 rate/distance/speed/goal
//    decorator is open. Leaves bound to a fact (`reads`) and leaves with a single allowed
//    outcome do not consult the oracle. `for_each_successor` enumerates every answer sequence.
//  * The policy statuses of the tick are an input (index = PolicySet action). An action node
//    that performs x and is gated is gated on every tick it is ticked, RUNNING or not: when x
//    is Forbidden or Conflict it is halted if it was RUNNING, returns FAILURE, does not consult
//    the oracle, does not execute, and makes no effects. Pre-conditions (_failureIf, ...) are
//    checked before the gate, post-conditions after it (BT.CPP's executeTick order).
//  * Effects of leaves that return SUCCESS are collected in TickResult::next_facts (atoms) and
//    applied to mission variables in the state at the end of the tick: a condition ticked later
//    in the same tick still sees the tick's facts.
//  * The tick allocates one buffer of frames (as deep as the tree) and, on ticks where a leaf
//    with variable effects succeeds, a small buffer of pending values; the TickResult's
//    buffers are reused once it has been used with the same tree.
//  * A tick is an explicit-stack machine (bt/src/executor_context.hpp) that stops at each
//    oracle question; for_each_successor checkpoints it there and undoes each answer's writes
//    (bt/src/undo_trail.hpp) instead of replaying the tick's prefix, so the k answer sequences
//    of a tick cost O(k) ticks' work in total when each answer ends or continues the tick.
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "pdbt/bt/status.hpp"
#include "pdbt/bt/tree.hpp"
#include "pdbt/logic/evaluator.hpp"

namespace pdbt::bt {

struct TreeState {
  std::vector<std::int32_t> words;

  bool operator==(const TreeState&) const = default;
  std::size_t hash() const;  // FNV-1a over the words
};

/// All nodes IDLE, all memory zero, the blackboard at its initial values.
TreeState initial_state(const Tree& tree);
inline Status stored_status(const TreeState& state, int node) {
  return static_cast<Status>(state.words[static_cast<std::size_t>(node)]);
}

/// What the environment decides while a tick runs (see the contract above).
class Oracle {
 public:
  virtual ~Oracle() = default;
  /// The outcome of leaf `node`; must be one of `allowed` (two or more of RUNNING, SUCCESS,
  /// FAILURE).
  virtual Status leaf_outcome(int node, StatusMask allowed) = 0;
  /// Whether the gate of a Nav2 gated decorator is open (its period/distance elapsed, its goal
  /// updated, its path longer) on this tick.
  virtual bool gate_open(int node) = 0;
};

struct TickInput {
  const logic::Valuation* facts = nullptr;  // per policy atom; nullptr: no facts (all false)
  /// Effective status per policy action; nullptr: no policies (nothing is gated).
  const std::vector<logic::ActionStatus>* statuses = nullptr;
  Oracle* oracle = nullptr;  // may be nullptr when the tree has no non-deterministic leaf
};

/// One node's return in a tick, in the order the returns happened (children before parents).
struct TickEvent {
  int node;
  Status status;
};

struct TickResult {
  Status root = Status::Idle;
  std::vector<TickEvent> events;  // every return of every ticked node
  /// The root's return of each executeTick of the tick: one, or (tick mode once) one more
  /// for each time the root returned RUNNING with the wake-up signal pending.
  std::vector<Status> root_ticks;
  std::vector<Status> returned;         // per node: its last return this tick, Idle if not ticked
  std::vector<int> halted;              // leaves halted while RUNNING this tick
  std::vector<int> gated;               // action nodes the policy gate stopped this tick
  std::vector<int> executed;            // leaves performing an action that ran (RUNNING/SUCCESS)
  std::vector<std::uint8_t> executing;  // per action: performed (RUNNING or SUCCESS) this tick
  logic::Valuation next_facts;          // the tick's facts with the effects applied
  std::string error;                    // non-empty: BT.CPP would throw, or the tick looped
  int error_node = -1;

  bool ok() const { return error.empty(); }
};

class Executor {
 public:
  /// `action_count`: the number of policy actions (size of TickResult::executing).
  explicit Executor(const Tree& tree, int action_count = 0);

  /// Ticks the root once (Tree::tickExactlyOnce) or, in tick mode once, as Tree::tickOnce
  /// does: again at once while it returns RUNNING and the wake-up signal is pending (the
  /// inner ticks share the tick's input; timers do not advance in them). Updates `state`.
  void tick(TreeState& state, const TickInput& input, TickResult& out) const;
  /// The pure form: returns the successor state.
  TreeState step(const TreeState& state, const TickInput& input, TickResult& out) const;
  /// Halts the whole tree (BT.CPP's haltTree): every RUNNING node is halted, statuses become
  /// IDLE. Memory nodes keep what BT.CPP keeps (SequenceWithMemory's index, RunOnce's flag).
  /// A TryCatch with catch_on_halt ticks its catch child here, asking `oracle` as a tick does;
  /// without one (nullptr), a leaf of it that needs an answer returns FAILURE.
  void halt_all(TreeState& state, Oracle* oracle = nullptr) const;

  const Tree& tree() const { return *tree_; }
  int action_count() const { return action_count_; }
  /// Ceiling on node returns within one tick before the tick is declared non-terminating
  /// (BTCPP_format 3 loops, and in tick mode once a wake-up signal emitted on every inner
  /// tick: v4 Repeat/Retry yield between iterations).
  static constexpr int kMaxReturnsPerTick = 1 << 20;

 private:
  const Tree* tree_;
  int action_count_;
};

/// One answer the oracle gave, as recorded by for_each_successor.
struct OracleChoice {
  int node;
  bool gate;       // a gate question (else a leaf outcome)
  Status outcome;  // the leaf's outcome (when !gate)
  bool open;       // the gate's answer (when gate)
};

/// Calls `visit(next_state, result, choices)` once for every distinct sequence of oracle answers
/// of one tick from `state` (depth-first, answers ordered RUNNING < SUCCESS < FAILURE and
/// closed < open). Returns the number of successors; stops early when `visit` returns false.
/// A tree with a TryCatch whose catch_on_halt is true can ask while halting, inside a kind's
/// tick(): its successors are enumerated by replaying the tick once per answer sequence.
std::size_t for_each_successor(const Executor& executor, const TreeState& state,
                               const logic::Valuation* facts,
                               const std::vector<logic::ActionStatus>* statuses,
                               const std::function<bool(const TreeState&, const TickResult&,
                                                        const std::vector<OracleChoice>&)>& visit);

}  // namespace pdbt::bt
