#pragma once
// One search pass of the explicit engine (mc_explicit.hpp): McModel restricted to a subset of
// the properties. A pass state keeps only what those properties need:
//   [ tree words | persistent atoms | held numbers | the pass's respond counters | tick word ]
// The other properties' counters never influence the tree, the environment or the pass's
// properties, so a BFS over pass states gives the same verdicts and the same shortest traces
// as a BFS over the product of all monitors (which multiplies the state space).
//
// Per state the work is kept to what can tell transitions apart (all exact quotients):
//  * valuations are enumerated once per (base, open) environment and kept once per signature
//    (atoms the tree reads, persistent atoms, the values of the pass's atom-only sub-formulas
//    (property_observables.hpp), statuses, conflict);
//  * a tick is computed once per class of valuations that agree on what that tick read: the
//    atoms of the nodes it executed (conditions, scripts), whether the gated actions it ticked
//    are blocked (forbidden or in conflict: all the gate asks), the persistent atoms (they become
//    the next state) and the atoms of on-halted scripts; the executor is a deterministic function
//    of those (bt/executor.hpp);
//  * within a class, valuations with equal property signatures (atom-only sub-formulas,
//    statuses, conflict) give equal outcomes and successors and are evaluated once; successors
//    equal in (class, oracle answers, counters) are handed out once;
//  * the answer sequences of a tick that reach a question in the same state as an earlier one
//    (as far as the pass looks: the returns of the nodes its formulas name) are not continued
//    (bt/distinct_successors.hpp): their successors would repeat earlier ones.
#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "pdbt/bt/distinct_successors.hpp"
#include "pdbt/mc/model.hpp"
#include "pdbt/mc/property_observables.hpp"
#include "pdbt/mc/result.hpp"

namespace pdbt::mc::detail {

/// One environment choice of a pass: a representative valuation.
struct PassChoice {
  std::uint64_t valuation = 0;
  const Situation* situation = nullptr;
  std::vector<bool> facts;
  std::uint64_t blocked = 0;   // bit x: action x is forbidden or in conflict (the gate closes)
  std::uint64_t observed = 0;  // what the pass's formulas see of it (PropertyObservables)
};

/// One executor tick of a class (one oracle answer sequence).
struct PassSuccessor {
  std::vector<std::int32_t> tree_words;
  std::vector<bt::Status> returned;
  std::vector<bool> executing;
  std::uint64_t next_persistent = 0;
  std::vector<std::optional<std::int64_t>> number_sets;  // per held number (held_numbers.hpp)
  bt::Status root = bt::Status::Idle;
  bool ok = true;
  std::vector<bt::OracleChoice> choices;
  // Counter values and held numbers' words (emit key, one per handed-out successor state).
  std::vector<std::int32_t> emitted;
  bool emitted_once = false;
};

/// What a visitor sees of one transition. Pointers are valid during the call only.
struct PassTransition {
  const PassChoice* choice = nullptr;
  const PassSuccessor* successor = nullptr;
  const bt::TickView* view = nullptr;
  const bt::MonitorResult* outcomes = nullptr;      // per active pass property (active() order)
  const std::vector<std::int32_t>* next = nullptr;  // nullptr: the run ends, or already handed out
};

class PassVisitor {
 public:
  virtual ~PassVisitor() = default;
  /// Returns false to stop the expansion.
  virtual bool visit(const PassTransition& t) = 0;
};

/// What stops a state's expansion before it is complete: the search's deadline, and caps on the
/// environment choices one state may keep (2^n valuations of n free atoms the tree reads are
/// all distinct, so no quotient keeps them few). 0: no cap.
struct ExpansionLimits {
  Deadline deadline;
  std::uint64_t max_choices = 0;
  std::uint64_t max_bytes = 0;
};

class PassModel {
 public:
  /// `properties`: indices into the model's PropertySet.
  PassModel(const McModel& model, std::vector<int> properties);

  void set_limits(ExpansionLimits limits) { limits_ = std::move(limits); }
  /// After expand() returned false without the visitor stopping it: the deadline passed
  /// (timed_out()) or a cap was met (the reason in words); the expansion is incomplete.
  bool timed_out() const { return timed_out_; }
  const std::string& cap_reason() const { return cap_reason_; }

  const McModel& model() const { return *model_; }
  const std::vector<int>& properties() const { return properties_; }
  /// Global indices of the properties still evaluated, in MonitorResult order.
  const std::vector<int>& active() const { return active_; }
  int words() const { return words_; }
  /// Initial store widths: 3 bits for each node's stored status (IDLE..FAILURE; SKIPPED is
  /// never stored), the zig-zag width of its bound for each bounded memory word
  /// (bt::memory_maxima), 0 for the rest. Reserving them costs a few bits per state and saves
  /// re-packing the whole store each time one of these words is first non-zero.
  std::vector<int> store_widths() const;
  /// The words [begin, end) of a pass state that hold the respond counters.
  std::pair<int, int> counter_words() const {
    return {counter_begin_, counter_begin_ + counter_count_};
  }
  std::vector<std::int32_t> initial_state() const;

  /// Visits the transitions of `state`. With `all` false, duplicates (same property signature
  /// in a class, same successor state) are skipped; with `all`, every represented transition
  /// is visited with its successor (for rebuilding traces). Returns false when stopped.
  bool expand(const std::vector<std::int32_t>& state, PassVisitor& visitor, bool all = false);
  /// Stops evaluating a decided always/reachable property; a respond property stays active
  /// (its counter is part of the state).
  void retire(int property);

  std::uint64_t executor_ticks() const { return executor_ticks_; }
  /// Transitions represented so far (valuation classes x oracle answers).
  std::uint64_t transitions() const { return transitions_; }

 private:
  struct PropertySignature {
    std::uint64_t atoms = 0, statuses = 0;
    bool conflict = false;
    bool operator==(const PropertySignature&) const = default;
  };
  struct TickClass {
    std::uint64_t atom_mask = 0, atoms = 0;
    std::uint64_t status_mask = 0, status_key = 0;  // bit per action: blocked
    std::size_t first = 0, count = 0;               // into pool_
    std::vector<PropertySignature> signatures;
  };
  bool emitted(const PassSuccessor& s, const std::vector<std::int32_t>& key) const;
  /// The expansion's transitions for one choice of the held numbers' values.
  bool expand_choices(const std::vector<std::int32_t>& state, const McModel::Environment& env,
                      const std::vector<std::int64_t>& numbers, PassVisitor& visitor, bool all);
  /// emit_key_ for successor `s` after monitor_ advanced: its counters, then its number words.
  void held_numbers_next(const std::vector<std::int64_t>& numbers, const PassSuccessor& s);
  const std::vector<PassChoice>& choices(std::uint64_t base, std::uint64_t open);
  std::size_t class_of(const std::vector<std::int32_t>& state, const PassChoice& choice);
  void rebuild_subset();
  /// Whether this expansion already handed out `next` (else remembers it).
  bool seen_locally(const std::vector<std::int32_t>& next);

  /// Counts one enumerated valuation (and `kept` choices) against the limits; false to stop.
  bool within_limits(std::uint64_t enumerated, std::size_t kept);
  /// The same for the successors of one state kept in pool_ (one per oracle answer sequence of
  /// each class): a tick of k leaves that may each return any status has 3^k of them.
  bool successors_within_limits();

  const McModel* model_;
  ExpansionLimits limits_;
  bool timed_out_ = false;
  std::string cap_reason_;
  std::vector<int> properties_;
  std::vector<int> active_;
  bt::PropertySet subset_;  // the active properties, counters renumbered to pass slots
  int tree_words_ = 0, persistent_begin_ = 0, number_begin_ = 0, number_words_ = 0;
  int counter_begin_ = 0, counter_count_ = 0;
  int tick_word_ = 0, tick_cap_ = 1, words_ = 0;
  std::uint64_t formula_atoms_ = 0, observable_ = 0, halt_atoms_ = 0;
  PropertyObservables observables_;        // of the pass's formulas; observable_ holds
                                           // formula_atoms_ only when it is not usable()
  std::vector<std::uint64_t> node_atoms_;  // per node: atoms its conditions and scripts read
  std::vector<int> node_action_;           // per node: the gated action it performs, or -1
  // Nodes whose status the pass's formulas read (observed), nodes that read atoms or consult
  // the gate when they return (watched: the tick classes' masks).
  bt::DistinctBy distinct_by_;
  std::vector<std::pair<std::pair<std::uint64_t, std::uint64_t>, std::vector<PassChoice>>> cache_;
  std::vector<PassChoice> partial_;  // a stopped enumeration's choices
  std::vector<TickClass> classes_;
  std::vector<PassSuccessor> pool_;
  std::size_t pool_used_ = 0;
  bt::MonitorState monitor_;
  bt::MonitorResult outcomes_;
  std::vector<std::int32_t> next_;
  std::vector<std::int32_t> emit_key_;  // the successor's counters, then its number words
  std::vector<std::vector<std::int64_t>> number_values_;  // the tick's held-number choices
  bt::TreeState tree_state_;
  std::uint64_t executor_ticks_ = 0, transitions_ = 0;
  // Successors handed out by the current expansion: open addressing, slots stamped with the
  // expansion's generation (so clearing is free), entries = (hash, offset into the arena).
  std::vector<std::uint64_t> local_table_;
  std::vector<std::pair<std::uint64_t, std::size_t>> local_entries_;
  std::vector<std::int32_t> local_arena_;
  std::uint64_t generation_ = 0;
};

}  // namespace pdbt::mc::detail
