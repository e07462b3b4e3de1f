#pragma once
// The immutable description of one executable tree: the main BehaviorTree of a document with
// every SubTree inlined, node kinds resolved, parameters parsed, ports resolved through SubTree
// remapping, scripts compiled, and the layout of the run-time state (executor.hpp) fixed.
// Nodes are numbered in pre-order from 0 (the root); that number is the node's id everywhere
// (state, traces, model checker). The runtime state lives apart, in TreeState.
#include <array>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "pdbt/bt/document.hpp"
#include "pdbt/bt/nav2_distribution.hpp"
#include "pdbt/bt/node_kind.hpp"
#include "pdbt/bt/script.hpp"
#include "pdbt/bt/status.hpp"
#include "pdbt/bt/tick_mode.hpp"
#include "pdbt/logic/diagnostic.hpp"
#include "pdbt/logic/policy_set.hpp"
#include "pdbt/logic/rational.hpp"

namespace pdbt::bt {

/// A port (attribute) of a node instance after SubTree remapping.
struct Port {
  std::string name;
  std::string raw;      // as written on the node
  bool is_key = false;  // resolves to a blackboard entry
  std::string value;    // the literal it resolves to (when !is_key)
  int slot = -1;        // the blackboard slot (when is_key)
};

/// A change a leaf makes to the facts when it returns SUCCESS (applied from the next tick on).
struct Effect {
  enum Target : std::uint8_t { Atom, Variable } target = Atom;
  int index = 0;           // atom index, or blackboard slot of the mission variable
  std::int32_t value = 0;  // 0/1 for atoms
};

/// A held number's value after a leaf's SUCCESS (the binding's "sets"; number_dynamics.hpp).
struct NumberSet {
  int number = 0;  // index into PolicySet::numbers
  logic::Rational value;
};

/// What a leaf means, from the mission's bindings (mission.hpp). Unbound leaves are opaque.
struct LeafBehavior {
  bool bound = false;
  int performs = -1;                  // policy action index, -1: none
  bool gated = true;                  // consult the policy gate (only when performs >= 0)
  StatusMask outcomes = kAnyOutcome;  // what the environment may make it return
  int reads = -1;                     // atom index: the leaf returns SUCCESS iff the atom holds
  std::vector<Effect> effects;
  std::vector<NumberSet> sets;  // applied by the model checker from the tick's SUCCESS events
};

/// Script indices into Tree::scripts, -1 when absent. Order is BT.CPP's PreCond / PostCond.
enum PreIndex { kFailureIf, kSuccessIf, kSkipIf, kWhile };
enum PostIndex { kOnHalted, kOnFailure, kOnSuccess, kPost };

struct Node {
  NodeKind kind = NodeKind::Action;
  std::string id;    // registration ID: "Sequence", "MoveTowardsLocation", the SubTree's ID
  std::string name;  // the name attribute, may be empty
  std::string path;  // "MainTree/Fallback/MoveThroughRooms/Sequence[1]": unique, stable
  std::string tree;  // the <BehaviorTree> the element was written in
  int parent = -1;
  int first_child = 0;  // into Tree::child_ids
  int child_count = 0;
  bool declared = true;  // false: a leaf kind known neither as built-in nor in a TreeNodesModel
  std::vector<Port> ports;
  /// Kind-specific parameters (see executor.cpp): thresholds, cycle counts, tick counts, the
  /// script of Script/Precondition, the `else` status ...
  std::array<std::int32_t, 3> params{};
  int memory = 0;  // offset of the node's memory words in TreeState::words
  std::array<int, 4> pre{-1, -1, -1, -1};
  std::array<int, 4> post{-1, -1, -1, -1};
  LeafBehavior leaf;
  logic::SourceLocation location;

  bool is_leaf() const { return child_count == 0; }
  const Port* port(const std::string& port_name) const;
};

/// One port a Switch compares: absent (the default child / the case is skipped, as when
/// BT.CPP's getInput fails), a literal text, or a blackboard slot.
struct SwitchOperand {
  enum Kind : std::uint8_t { Absent, Literal, Slot } kind = Absent;
  std::string text;  // Literal: as written
  int slot = -1;     // Slot
};

/// The `variable` and `case_1..case_N` ports of a Switch node (Node::params[1] indexes them).
struct SwitchPorts {
  SwitchOperand variable;
  std::vector<SwitchOperand> cases;
};

/// The ports of a LoopInt/LoopDouble/LoopString/LoopBool node (Node::params[0] indexes them):
/// its queue, either a literal converted when the tree is built (as BT.CPP's constructor does)
/// or a blackboard slot read while the node runs, and the slot each element is written to.
struct LoopQueue {
  std::vector<ScriptValue> items;  // the literal queue's elements, in order
  int queue_slot = -1;             // >= 0: the queue is the string in this slot
  int value_slot = -1;             // -1: no `value` port (BT.CPP's setOutput then fails silently)
};

struct Tree {
  int format = 4;
  int tick_period_ms = 100;
  Nav2Distribution nav2 = Nav2Distribution::Jazzy;
  /// Set it with set_tick_mode(), which keeps the state layout (wake_words) in step.
  TickMode tick_mode = TickMode::ExactlyOnce;
  std::vector<Node> nodes;             // pre-order, nodes[0] is the root
  std::vector<int> child_ids;          // children of every node, contiguous per node
  std::vector<std::string> keys;       // blackboard slot names ("MoveRobot#1/target")
  std::vector<std::int32_t> key_init;  // initial value of every slot
  /// Per slot: the index of its two type words (script.hpp, ScriptBlackboard), -1 for an
  /// untyped slot. Slots that scripts read or write are typed, except mission variables.
  std::vector<int> key_typed;
  std::vector<std::int32_t> type_init;  // initial type words, two per typed slot
  /// Per slot: the index of its update-sequence word (BT.CPP's Entry::sequence_id, counting the
  /// writes of the entry since it was created), -1 for a slot no node watches.
  std::vector<int> key_sequence;
  int sequence_words = 0;  // = the number of watched slots; their words start at 0
  std::vector<Script> scripts;
  std::vector<std::string> strings;   // interned string literals; value = kStringBase + index
  std::vector<SwitchPorts> switches;  // per Switch node, in the order they were built
  std::vector<LoopQueue> loops;       // per Loop* node, in the order they were built
  /// The mission's enum names and values (BuildOptions::enums): Switch compares names by value,
  /// and scripts parse a string that names one as its value, as BT.CPP's StringToDouble does.
  std::vector<std::pair<std::string, std::int32_t>> enums;
  int status_words = 0;  // = nodes.size()
  int memory_words = 0;
  int gate_count = 0;  // Nav2 gated decorators (inputs chosen per tick)
  /// 1 when the state holds BT.CPP's pending wake-up signal (tick mode once and a node that
  /// emits it), else 0: the last word of TreeState.
  int wake_words = 0;

  static constexpr std::int32_t kStringBase = 1 << 24;

  std::span<const int> children(int node) const {
    const Node& n = nodes[static_cast<std::size_t>(node)];
    return {child_ids.data() + n.first_child, static_cast<std::size_t>(n.child_count)};
  }
  /// Words of TreeState: statuses, then node memory, then blackboard, then type words, then
  /// update-sequence words, then the pending wake-up signal (wake_words).
  std::size_t state_words() const {
    return std::size_t(status_words + memory_words + sequence_words) + keys.size() +
           type_init.size() + std::size_t(wake_words);
  }
  std::optional<int> find_path(const std::string& path) const;
  std::optional<int> find_key(const std::string& key) const;
};

struct BuildOptions {
  int tick_period_ms = 100;  // Delay/Timeout/Sleep milliseconds become ceil(ms / period) ticks
  Nav2Distribution nav2 = Nav2Distribution::Jazzy;  // the ports and behaviour of Nav2's nodes
  TickMode tick_mode = TickMode::ExactlyOnce;
  /// Policy atoms that scripts may read as facts; nullptr: none.
  const logic::PolicySet* symbols = nullptr;
  /// Enum constants scripts may use (the mission's variable values).
  std::vector<std::pair<std::string, std::int32_t>> enums;
  /// Blackboard keys of the root scope to create first (the mission's variables), with their
  /// initial values; they get slots 0..n-1 in this order.
  std::vector<std::pair<std::string, std::int32_t>> root_keys;
};

/// Builds the executable tree of `document`'s main tree. Unknown leaves load as undeclared
/// opaque actions; unknown nodes with children, misspelt built-ins, wrong child counts, missing
/// required ports, non-literal parameters and script errors are located errors; an undefined
/// SubTree becomes an opaque leaf with a warning.
logic::Result<Tree> build_tree(const Document& document, const BuildOptions& options = {});

/// The largest value each memory word of `node` holds (its Tree memory layout and the executor's
/// updates), one entry per word; empty for kinds without memory; -1 for a word without a bound
/// (Repeat/Retry/RecoveryNode/Delay/Timeout/Sleep with a negative count). The model checkers
/// size their encodings by it.
std::vector<std::int64_t> memory_maxima(const Node& node);

/// Whether `kind` can emit BT.CPP's wake-up signal (emitWakeUpSignal in BT.CPP 4.10: the
/// yielding SequenceWithMemory, AsyncSequence, AsyncFallback, Repeat and RetryUntilSuccessful,
/// and the timers of Delay, Timeout and Sleep).
bool emits_wake_up(NodeKind kind);
/// The first node of `tree` (pre-order) that can emit the wake-up signal, -1 if none (a
/// BTCPP_format 3 tree has none: its loops do not yield).
int wake_up_emitter(const Tree& tree);
/// Sets the tree's tick mode and its state layout: in mode once, a tree with a node that emits
/// the wake-up signal gets one more state word, the pending signal.
void set_tick_mode(Tree& tree, TickMode mode);

}  // namespace pdbt::bt
