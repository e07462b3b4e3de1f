#pragma once
// The catalogue of node kinds pdbt knows the exact semantics of: BT.CPP v4's built-in controls,
// decorators and leaves, their v3 spellings, and Nav2's control nodes. docs/bt-semantics.md
// describes every kind with a table of what it does for each child status.
#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace pdbt::bt {

enum class NodeCategory : std::uint8_t { Control, Decorator, Action, Condition, SubTree };
const char* to_string(NodeCategory category);  // "Control", "Decorator", ...

enum class NodeKind : std::uint8_t {
  // Controls (BT.CPP v4).
  Sequence,            // halts and restarts from the first child on FAILURE
  SequenceWithMemory,  // v3: SequenceStar; resumes at the failed child after FAILURE
  ReactiveSequence,    // re-ticks every child from the first on every tick
  Fallback,            // v3 alias: Selector is not BT.CPP; Fallback only
  ReactiveFallback,
  Parallel,       // success_count / failure_count, negative counts relative to children
  ParallelAll,    // max_failures
  IfThenElse,     // 2 or 3 children
  WhileDoElse,    // 2 or 3 children, condition re-checked every tick
  AsyncSequence,  // Sequence that yields RUNNING after a child that succeeded within the tick
  AsyncFallback,  // Fallback that yields RUNNING after a child that failed within the tick
  Switch2,        // variable, case_1..case_N: ticks the matching child, the last is the default
  Switch3,
  Switch4,
  Switch5,
  Switch6,
  TryCatch,  // children 0..N-2 as a sequence; the last child runs after a failure (catch_on_halt)
  // Nav2 controls.
  PipelineSequence,  // re-ticks completed children while a later one runs
  RecoveryNode,      // child 0 action, child 1 recovery; number_of_retries
  RoundRobin,        // one child per tick, starting after the last one ticked
  // Decorators (BT.CPP v4).
  Inverter,
  ForceSuccess,
  ForceFailure,
  Repeat,                   // num_cycles
  RetryUntilSuccessful,     // num_attempts (v3 spelling RetryUntilSuccesful accepted)
  KeepRunningUntilFailure,  // SUCCESS becomes RUNNING
  RunOnce,                  // then_skip
  Delay,                    // delay_msec, measured in ticks of the mission's tick period
  Timeout,                  // msec, measured in ticks
  Precondition,             // if / else
  SubTree,                  // inlined subtree; transparent for statuses
  BlackboardCheck,          // v3 BlackboardCheckString/Int/Double: value_A == value_B gates
  LoopInt,                  // queue: pops one element per child run into `value`; if_empty
  LoopDouble,
  LoopString,
  LoopBool,
  SkipUnlessUpdated,  // entry: ticks the child when the entry was written since last seen, else
                      // SKIPPED
  WaitValueUpdate,    // as SkipUnlessUpdated, RUNNING instead of SKIPPED
  // Nav2 decorators. Their time/distance/message gate is an input chosen per tick.
  RateController,         // hz: the child is (re)started only when the gate opens
  DistanceController,     // distance
  SpeedController,        // min_rate/max_rate...
  GoalUpdatedController,  // ticks the child only when the goal was updated
  GoalUpdater,            // transparent; updates the goal blackboard entry
  PathLongerOnApproach,   // ticks the child only when the new path is longer near the goal
  SingleTrigger,          // ticks its child only once, then FAILURE
  // Built-in leaves.
  AlwaysSuccess,
  AlwaysFailure,
  Script,           // code: assignments; SUCCESS
  ScriptCondition,  // code: a boolean expression; SUCCESS iff true
  SetBlackboard,    // output_key := value; SUCCESS
  Sleep,            // msec, in ticks: RUNNING until elapsed, then SUCCESS
  WasEntryUpdated,  // entry: SUCCESS iff the entry was written since this node last looked
  UnsetBlackboard,  // key: removes the entry; SUCCESS
  // Leaves whose meaning comes from the mission's bindings.
  Action,
  Condition,
  // A node with children whose semantics pdbt does not know (declared in a TreeNodesModel):
  // treated as an opaque leaf that never ticks its children.
  OpaqueControl,
};

/// Every kind, in declaration order: what generators and completeness tests iterate over.
/// A switch over NodeKind lists every enumerator and has no `default:`, so adding a kind fails
/// to compile (-Wswitch, warnings are errors) until each switch handles it.
inline constexpr std::array kAllNodeKinds = {
    NodeKind::Sequence,
    NodeKind::SequenceWithMemory,
    NodeKind::ReactiveSequence,
    NodeKind::Fallback,
    NodeKind::ReactiveFallback,
    NodeKind::Parallel,
    NodeKind::ParallelAll,
    NodeKind::IfThenElse,
    NodeKind::WhileDoElse,
    NodeKind::AsyncSequence,
    NodeKind::AsyncFallback,
    NodeKind::Switch2,
    NodeKind::Switch3,
    NodeKind::Switch4,
    NodeKind::Switch5,
    NodeKind::Switch6,
    NodeKind::TryCatch,
    NodeKind::PipelineSequence,
    NodeKind::RecoveryNode,
    NodeKind::RoundRobin,
    NodeKind::Inverter,
    NodeKind::ForceSuccess,
    NodeKind::ForceFailure,
    NodeKind::Repeat,
    NodeKind::RetryUntilSuccessful,
    NodeKind::KeepRunningUntilFailure,
    NodeKind::RunOnce,
    NodeKind::Delay,
    NodeKind::Timeout,
    NodeKind::Precondition,
    NodeKind::SubTree,
    NodeKind::BlackboardCheck,
    NodeKind::LoopInt,
    NodeKind::LoopDouble,
    NodeKind::LoopString,
    NodeKind::LoopBool,
    NodeKind::SkipUnlessUpdated,
    NodeKind::WaitValueUpdate,
    NodeKind::RateController,
    NodeKind::DistanceController,
    NodeKind::SpeedController,
    NodeKind::GoalUpdatedController,
    NodeKind::GoalUpdater,
    NodeKind::PathLongerOnApproach,
    NodeKind::SingleTrigger,
    NodeKind::AlwaysSuccess,
    NodeKind::AlwaysFailure,
    NodeKind::Script,
    NodeKind::ScriptCondition,
    NodeKind::SetBlackboard,
    NodeKind::Sleep,
    NodeKind::WasEntryUpdated,
    NodeKind::UnsetBlackboard,
    NodeKind::Action,
    NodeKind::Condition,
    NodeKind::OpaqueControl,
};
inline constexpr std::size_t kNodeKindCount = kAllNodeKinds.size();

namespace detail {
// True for the enumerators of NodeKind. The switch makes a new enumerator a compile error here;
// the asserts below then make it one until kAllNodeKinds lists it in its place.
constexpr bool is_node_kind(NodeKind kind) {
  switch (kind) {
    case NodeKind::Sequence:
    case NodeKind::SequenceWithMemory:
    case NodeKind::ReactiveSequence:
    case NodeKind::Fallback:
    case NodeKind::ReactiveFallback:
    case NodeKind::Parallel:
    case NodeKind::ParallelAll:
    case NodeKind::IfThenElse:
    case NodeKind::WhileDoElse:
    case NodeKind::AsyncSequence:
    case NodeKind::AsyncFallback:
    case NodeKind::Switch2:
    case NodeKind::Switch3:
    case NodeKind::Switch4:
    case NodeKind::Switch5:
    case NodeKind::Switch6:
    case NodeKind::TryCatch:
    case NodeKind::PipelineSequence:
    case NodeKind::RecoveryNode:
    case NodeKind::RoundRobin:
    case NodeKind::Inverter:
    case NodeKind::ForceSuccess:
    case NodeKind::ForceFailure:
    case NodeKind::Repeat:
    case NodeKind::RetryUntilSuccessful:
    case NodeKind::KeepRunningUntilFailure:
    case NodeKind::RunOnce:
    case NodeKind::Delay:
    case NodeKind::Timeout:
    case NodeKind::Precondition:
    case NodeKind::SubTree:
    case NodeKind::BlackboardCheck:
    case NodeKind::LoopInt:
    case NodeKind::LoopDouble:
    case NodeKind::LoopString:
    case NodeKind::LoopBool:
    case NodeKind::SkipUnlessUpdated:
    case NodeKind::WaitValueUpdate:
    case NodeKind::RateController:
    case NodeKind::DistanceController:
    case NodeKind::SpeedController:
    case NodeKind::GoalUpdatedController:
    case NodeKind::GoalUpdater:
    case NodeKind::PathLongerOnApproach:
    case NodeKind::SingleTrigger:
    case NodeKind::AlwaysSuccess:
    case NodeKind::AlwaysFailure:
    case NodeKind::Script:
    case NodeKind::ScriptCondition:
    case NodeKind::SetBlackboard:
    case NodeKind::Sleep:
    case NodeKind::WasEntryUpdated:
    case NodeKind::UnsetBlackboard:
    case NodeKind::Action:
    case NodeKind::Condition:
    case NodeKind::OpaqueControl:
      return true;
  }
  return false;
}
constexpr bool all_node_kinds_in_order() {
  for (std::size_t i = 0; i < kNodeKindCount; ++i) {
    if (kAllNodeKinds[i] != static_cast<NodeKind>(i) || !is_node_kind(kAllNodeKinds[i]))
      return false;
  }
  return !is_node_kind(static_cast<NodeKind>(kNodeKindCount));
}
}  // namespace detail
static_assert(detail::all_node_kinds_in_order(),
              "kAllNodeKinds must list every NodeKind enumerator, in declaration order");

/// Facts about a kind: its BT.CPP registration name, category and allowed child counts.
struct KindInfo {
  NodeKind kind;
  const char* name;  // BT.CPP v4 registration ID, e.g. "SequenceWithMemory"
  NodeCategory category;
  int min_children;
  int max_children;  // -1: unbounded
};

const KindInfo& kind_info(NodeKind kind);
/// Whether halt() of this kind zeroes its memory words. SequenceWithMemory keeps its index
/// (BT.CPP leaves the reset commented out), RunOnce its flag, Precondition its children-running
/// flag. The executor, the Z3 encoding and the Promela export all follow this one list.
bool halt_clears_memory(NodeKind kind);
/// False for Action, Condition and OpaqueControl, the kinds of tags that name no built-in.
bool is_builtin(NodeKind kind);
/// The built-in kind registered under `tag` (v4 names, v3 aliases such as SequenceStar), if any.
std::optional<NodeKind> builtin_kind(std::string_view tag, int format);
/// Every built-in registration name, for spelling suggestions.
const std::vector<std::string>& builtin_names();
/// True for the Nav2 kinds, whose gate input is chosen per tick.
bool is_nav2_gated(NodeKind kind);
/// The number of cases of Switch2..Switch6 (2..6); 0 for every other kind.
int switch_cases(NodeKind kind);
/// True for LoopInt, LoopDouble, LoopString and LoopBool.
bool is_queue_loop(NodeKind kind);
/// True for SkipUnlessUpdated, WaitValueUpdate and WasEntryUpdated, whose params[0] is the slot
/// of the entry whose update sequence they watch.
bool watches_entry(NodeKind kind);
/// True for the kinds whose params[0] is a script index (-1: none): Script's and
/// ScriptCondition's code, Precondition's `if`.
bool has_script_param(NodeKind kind);

}  // namespace pdbt::bt
