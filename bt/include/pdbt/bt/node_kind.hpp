#pragma once
// The catalogue of node kinds pdbt knows the exact semantics of: BT.CPP v4's built-in controls,
// decorators and leaves, their v3 spellings, and Nav2's control nodes. docs/bt-semantics.md
// describes every kind with a table of what it does for each child status.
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
  Parallel,     // success_count / failure_count, negative counts relative to children
  ParallelAll,  // max_failures
  IfThenElse,   // 2 or 3 children
  WhileDoElse,  // 2 or 3 children, condition re-checked every tick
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
  // Leaves whose meaning comes from the mission's bindings.
  Action,
  Condition,
  // A node with children whose semantics pdbt does not know (declared in a TreeNodesModel):
  // treated as an opaque leaf that never ticks its children.
  OpaqueControl,
};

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
/// The built-in kind registered under `tag` (v4 names, v3 aliases such as SequenceStar), if any.
std::optional<NodeKind> builtin_kind(std::string_view tag, int format);
/// Every built-in registration name, for spelling suggestions.
const std::vector<std::string>& builtin_names();
/// True for the Nav2 kinds, whose gate input is chosen per tick.
bool is_nav2_gated(NodeKind kind);

}  // namespace pdbt::bt
