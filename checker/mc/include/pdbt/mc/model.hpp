#pragma once
// The abstract model of a mission (docs/verification.md, "The abstraction"): a finite
// transition system whose transitions are ticks of the bt/ executor.
//
// A state is a flat vector of int32 words (McModel::layout()):
//   [ tree state words (bt::TreeState: node statuses, node memory, blackboard incl. variables)
//   | one word per persistent atom (sticky / fixed / never: the value after the last tick's
//     effects; free and operator atoms are chosen afresh every tick, so they are not stored)
//   | two words per held int number (its value, and whether a leaf set it; held_numbers.hpp)
//   | one word per respond-property counter (bt::MonitorState)
//   | the tick word: 0 before tick 1, else the number of the last tick, saturated at the
//     largest constant `ticks` is compared with + 1 (so `ticks` formulas stay exact) ]
// One transition = one tick: (1) the environment picks the held numbers' values and the tick's
// facts and orders as their dynamics allow, keeping only valuations that satisfy the ontology
// axioms and constraints; (2) the logic/ evaluator gives the effective statuses; (3) the bt/
// executor ticks the root once with the gate, every answer sequence of its oracle (leaf outcomes,
// Nav2 gates) being a branch (bt::for_each_successor); (4) the property monitor advances; (5)
// effects become the persistent facts of the next state. A tick whose root returns SUCCESS/FAILURE
// (without "repeat") or whose tick does not terminate is the run's last: it has no successor state.
//
// The tick semantics are the executor's, not re-implemented here: shared code is agreement by
// construction. Engines (explicit BFS, and Z3-based ones) take their layout from here.
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <unordered_map>
#include <vector>

#include "pdbt/bt/executor.hpp"
#include "pdbt/bt/mission.hpp"
#include "pdbt/bt/property.hpp"
#include "pdbt/bt/property_monitor.hpp"
#include "pdbt/bt/tree.hpp"
#include "pdbt/logic/diagnostic.hpp"
#include "pdbt/logic/evaluator.hpp"
#include "pdbt/logic/policy_set.hpp"
#include "pdbt/mc/property_observables.hpp"

namespace pdbt::mc {

namespace detail {
struct ValuationSignature;
class HeldNumbers;
}  // namespace detail

/// How the environment may change an atom between ticks (the mission's "environment"). In the
/// abstraction `never` and `fixed` atoms still follow the effects of leaves (a leaf's SUCCESS
/// may set them); the environment itself never changes them after tick 1.
using Dynamics = bt::Dynamics;

/// Everything the abstraction needs, however the mission was loaded. Pointers must outlive the
/// model.
struct McSpec {
  const bt::Tree* tree = nullptr;
  const logic::PolicySet* policies = nullptr;
  const bt::PropertySet* properties = nullptr;
  std::vector<Dynamics> dynamics;  // per policy atom
  bool repeat = false;             // the mission ticks the tree afresh after SUCCESS/FAILURE
  /// Per policy number (bt/number_dynamics.hpp); empty or `free` entries: any value at each
  /// tick, through the regions' constraints. Held int numbers are kept in the state.
  std::vector<bt::NumberDynamics> numbers = {};
  /// When the policies compare numbers: the copy of them with their numbers' region
  /// constraints (number_regions.hpp) that `policies` points to, owned here.
  std::shared_ptr<const logic::PolicySet> with_regions = nullptr;
  /// Why the numbers cannot be modelled exactly (located errors); McModel::create and
  /// to_promela refuse a spec that has any. Both fields have initialisers, so that a
  /// brace-initialised spec may leave them out.
  std::vector<logic::Diagnostic> refusals = {};
};

/// The spec of a loaded mission with its compiled properties. Free numbers enter through their
/// regions' constraints; held int numbers through their values in the state; a held real
/// number is refused (mc/inexact-numbers, at its "environment" entry).
McSpec spec_of(const bt::LoadedMission& mission, const bt::PropertySet& properties);

/// For an engine that keeps no number's value (the probabilistic model; the explicit and the
/// symbolic engines and the Promela export keep a held int's): a located error
/// (mc/inexact-numbers, at the "environment" entry) naming `engine` and the first held number
/// of `spec`; nullopt when every number is free.
std::optional<logic::Diagnostic> held_number_refusal(const McSpec& spec, const std::string& engine);

/// The effective policy situation of one valuation (cached per valuation).
struct Situation {
  bool valid = false;  // satisfies axioms and constraints
  std::vector<logic::ActionStatus> statuses;
  std::vector<int> fired;  // policies whose condition holds
  bool any_conflict = false;
  std::uint64_t status_key = 0;  // statuses packed 3 bits each
  std::uint32_t blocked = 0;     // bit a: the policy gate stops action a (forbidden, conflict)
};

/// One transition, as handed to a visitor. References are valid during the visit only.
struct McTransition {
  std::uint64_t valuation = 0;  // the tick's facts and orders, bit i = atom i
  const Situation* situation = nullptr;
  const std::vector<bt::OracleChoice>* choices = nullptr;  // the oracle's answers
  bt::Status root = bt::Status::Idle;
  bool tick_ok = true;  // the tick terminated without an executor error
  const std::string* tick_error = nullptr;
  bool last = false;                                // the run ends with this tick (no successor)
  const bt::TickView* view = nullptr;               // what the properties saw
  const bt::MonitorResult* monitor = nullptr;       // per property outcome of this tick
  const std::vector<std::int32_t>* next = nullptr;  // successor state (nullptr when last)
  /// The executor tick this transition comes from, numbered from 0 within one
  /// for_each_transition call: transitions with the same number have the same choices, root,
  /// tick_ok and last, and successor states that differ at most in the counter words and
  /// (for different values of the held numbers) the held numbers' words.
  std::size_t executor_tick = 0;
};

struct McLayout {
  int tree_words = 0;
  int persistent_begin = 0;
  std::vector<int> persistent_atoms;  // atom index per persistent word
  int number_begin = 0;               // the held numbers' words (held_numbers.hpp)
  int number_words = 0;
  int counter_begin = 0;
  int counter_count = 0;
  int tick_word = 0;
  int tick_cap = 1;
  int words = 0;
};

class McModel {
 public:
  /// Checks the spec (at most 64 atoms, 21 actions; one dynamics entry per atom).
  static logic::Result<std::shared_ptr<McModel>> create(const McSpec& spec);

  const McSpec& spec() const { return spec_; }
  const McLayout& layout() const { return layout_; }
  const bt::Executor& executor() const { return executor_; }

  std::vector<std::int32_t> initial_state() const;

  /// Calls `visit` for every transition from `state` (every allowed valuation × every oracle
  /// answer sequence; valuations indistinguishable by the tree, the properties, the statuses
  /// and the next state are visited once); stops when `visit` returns false. Returns false when
  /// stopped. Not reentrant: `visit` must not call it on the same model. A state that leaves
  /// more than kMaxEnumeratedAtoms atoms to the environment (2^n valuations) is not enumerated:
  /// nothing is visited and it returns false (too_wide() says whether that was the reason).
  bool for_each_transition(const std::vector<std::int32_t>& state,
                           const std::function<bool(const McTransition&)>& visit) const;

  static constexpr int kMaxEnumeratedAtoms = 24;
  /// Whether `state` leaves more than kMaxEnumeratedAtoms atoms to the environment.
  bool too_wide(const std::vector<std::int32_t>& state) const;

  /// The cached situation of a valuation.
  const Situation& situation(std::uint64_t valuation) const;
  /// The situation of a valuation, computed without caching it (for enumerations that keep
  /// only a few representatives).
  Situation compute_situation(std::uint64_t valuation) const;
  /// The valuation as a vector (index = atom).
  std::vector<bool> facts_of(std::uint64_t valuation) const;
  /// Per-state counts of valuations/transitions explored so far (for stats).
  std::uint64_t executor_ticks() const { return executor_ticks_; }

  /// What the environment may choose at the next tick from a state: atoms in `base` are true
  /// and fixed, atoms in `open` take any value (subject to the ontology), the others are false.
  struct Environment {
    std::uint64_t base = 0;
    std::uint64_t open = 0;
  };
  /// `first_tick`: the state is the initial one; `persistent`: bit i = stored value of atom i.
  Environment environment(bool first_tick, std::uint64_t persistent) const;
  /// The environment of one tick with the held numbers' `values`: their comparison atoms
  /// fixed by the values, not left open.
  Environment with_numbers(Environment env, const std::vector<std::int64_t>& values) const;
  /// The held numbers (held_numbers.hpp); empty() when every number is free.
  const detail::HeldNumbers& held_numbers() const { return *held_; }
  /// The stored values of the persistent atoms of `state` (bit i = atom i).
  std::uint64_t persistent_values(const std::vector<std::int32_t>& state) const;
  /// Atoms stored in states (sticky, fixed, never).
  std::uint64_t persistent_mask() const { return persistent_mask_; }
  /// What the properties see of one tick (docs/verification.md): the tick's facts and
  /// situation, and the executor's node returns, executed actions and tree words after the
  /// tick. Pointers must outlive the view.
  bt::TickView tick_view(int tick, const std::vector<bool>& facts,
                         const std::vector<logic::ActionStatus>& statuses, bool any_conflict,
                         const std::vector<bool>& executing, const bt::Status* returned,
                         const std::int32_t* tree_words, bool tick_ok) const;
  /// Whether a tick ends the run (an executor error, or a completed root without "repeat").
  bool ends_run(bool tick_ok, bt::Status root) const {
    return !tick_ok || (!spec_.repeat && bt::is_completed(root));
  }
  /// One environment choice: a valid valuation, representative of all valuations with the
  /// same signature (atoms the tree reads, persistent atoms, values of the properties'
  /// atom-only sub-formulas, policy statuses, conflict).
  struct Choice {
    std::uint64_t valuation;
    const Situation* situation;
    std::vector<bool> facts;
  };
  /// The representatives of the valuations an Environment allows, in increasing order of the
  /// open atoms' bits (cached per environment). Valuations of one signature give identical
  /// transitions from any state, for any subset of the properties.
  const std::vector<Choice>& choices(std::uint64_t base, std::uint64_t open) const;
  /// For every valuation an Environment allows, the index in choices(base, open) of the choice
  /// that represents it, or -1 when the valuation violates the ontology axioms or constraints.
  /// Entry m is the valuation `base` with the j-th open atom (in increasing bit order) set iff
  /// bit j of m is. For weighting each representative by the probability of the valuations it
  /// stands for (the probabilistic model).
  std::vector<int> representatives(std::uint64_t base, std::uint64_t open) const;

  /// Atoms some condition leaf or script of the tree reads.
  std::uint64_t tree_atoms() const { return tree_relevant_; }

 private:
  explicit McModel(const McSpec& spec);
  struct Successor {  // one executor tick of a group
    /// The successor state: the tree's words, the persistent atoms and the tick, then the held
    /// numbers and the counters, which each transition of this tick writes before its visit.
    std::vector<std::int32_t> words;
    std::vector<bt::Status> returned;
    std::vector<bool> executing;
    std::uint64_t next_facts = 0;
    std::vector<std::optional<std::int64_t>> number_sets;  // per held number
    bt::Status root = bt::Status::Idle;
    bool ok = true;
    std::string error;
    std::vector<bt::OracleChoice> choices;
    // What the tick read: node_reads_ of every node that returned (a node returned this tick
    // iff it has an event, iff its TickResult::returned is not Idle).
    std::uint64_t read_atoms = 0;
    std::uint32_t read_actions = 0;
  };
  struct PairHash {
    std::size_t operator()(const std::pair<std::uint64_t, std::uint64_t>& p) const {
      return std::hash<std::uint64_t>()(p.first * 0x9e3779b97f4a7c15ull ^ p.second);
    }
  };

  detail::ValuationSignature signature_of(std::uint64_t valuation, const Situation& sit,
                                          const std::vector<bool>& facts) const;
  void successors_for(const std::vector<std::int32_t>& state, std::uint64_t valuation,
                      const Situation& situation, std::vector<Successor>& out,
                      std::size_t& count) const;

  McSpec spec_;
  McLayout layout_;
  std::shared_ptr<const detail::HeldNumbers> held_;
  bt::Executor executor_;
  std::uint64_t tree_relevant_ = 0;  // atoms the tree reads (conditions, scripts)
  std::uint64_t persistent_mask_ = 0;
  std::uint64_t property_atoms_ = 0;  // atoms some property formula reads
  std::uint64_t script_atoms_ = 0;    // atoms some script reads (always compared)
  // Per node: the atom it reads and its gated action when ticked (0 when none), indexed by node.
  struct NodeReads {
    std::uint64_t atoms = 0;
    std::uint32_t actions = 0;
  };
  std::vector<NodeReads> node_reads_;
  // What the properties see of a valuation (property_observables.hpp).
  PropertyObservables property_observables_;
  mutable std::unordered_map<std::pair<std::uint64_t, std::uint64_t>, std::vector<Choice>, PairHash>
      choice_cache_;
  // Scratch buffers of for_each_transition (a model is used by one thread at a time).
  // The executor's ticks from the state being expanded, one group per class of valuations
  // that agree on what those ticks read (read_mask, status_mask).
  struct Group {
    std::uint64_t valuation = 0;
    std::uint32_t blocked = 0;
    std::uint64_t read_mask = 0;        // atoms the ticks read, and the persistent atoms
    std::uint32_t blocked_mask = 0;     // actions whose gate the ticks consult
    std::size_t first_tick = 0;         // McTransition::executor_tick of successors[0]
    std::vector<Successor> successors;  // the first `count` are this state's
    std::size_t count = 0;
  };
  bool reads_alike(const Group& group, std::uint64_t valuation, const Situation& sit) const;
  void restrict_to_reads(Group& group) const;
  /// Fills in the successor words of a fresh group that do not depend on the transition.
  void complete_successors(Group& group, int view_tick) const;
  mutable std::vector<Group> groups_;
  mutable bt::MonitorState monitor_scratch_;
  mutable bt::MonitorResult outcome_scratch_;
  mutable std::unordered_map<std::uint64_t, Situation> situations_;
  mutable std::uint64_t executor_ticks_ = 0;
  logic::Evaluator evaluator_;
};

}  // namespace pdbt::mc
