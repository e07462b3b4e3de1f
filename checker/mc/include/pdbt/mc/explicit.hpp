#pragma once
// The explicit-state engine: breadth-first search over McModel's states with a packed hashed
// store (mc_store.hpp). All properties are searched together (the product of all monitors)
// unless the respond counters multiply the states; then in passes: the always and reachable
// properties (no counter), the respond ones together, and at last one pass per respond property
// (docs/verification.md, "Passes"; each pass is an exact projection of the product). BFS order
// makes every counterexample (and witness) one with the fewest ticks. Caps (per pass) stop a
// search with `unknown` (never a verdict); a depth bound turns `holds` into "holds up to depth
// N".
#include <cstdint>

#include "pdbt/mc/model.hpp"
#include "pdbt/mc/result.hpp"

namespace pdbt::mc {

struct ExplicitOptions {
  std::uint64_t max_states = 50'000'000;  // 0: no cap
  std::uint64_t max_memory_mb = 4096;     // store bytes; 0: no cap
  int max_depth = 0;                      // ticks; 0: unbounded
  /// false: one search over the product of all monitors (the reference for the passes).
  bool split_passes = true;
  /// Shared by every pass; checked per state and inside a state's successor enumeration.
  Deadline deadline;
  /// Called about once a second during the search (none when empty).
  ProgressSink progress;
};

/// Runs the search and returns a result per property (McSpec::properties order) with traces.
McResult check_explicit(const McModel& model, const ExplicitOptions& options = {});

/// Rebuilds the full trace of a path of states (by successive states), ending with the
/// transition from the last state for which `property` has outcome `outcome`. Exposed for the
/// other engines, which find paths but not executor details. Returns nullopt if no transition
/// matches (a bug), or if a state of the path is too wide to enumerate (McModel::too_wide);
/// then `why` (when given) says so.
std::optional<Counterexample> rebuild_trace(const McModel& model,
                                            const std::vector<std::vector<std::int32_t>>& path,
                                            int property, bt::TickOutcome outcome,
                                            std::string* why = nullptr);

/// Replays a trace's recorded environment choices and oracle answers through the bt/ executor
/// from the initial state, and the monitor alongside; returns the monitor's outcome of
/// `property` at the last step (tests use it: every counterexample must reproduce).
bt::TickOutcome replay_trace(const McModel& model, const Counterexample& trace, int property);

}  // namespace pdbt::mc
