#pragma once
// The per-tick property monitor, shared by the model checker (which keeps MonitorState inside
// its product states) and the simulation (which runs it along one concrete run).
//
// Semantics (docs/verification.md):
//   always F      violated at the first tick where F is false.
//   reachable F   witnessed at the first tick where F is true (a run cannot violate it; the
//                 model checker says `violated` when no run reaches it).
//   respond P with Q within K
//                 whenever P holds at tick t, Q must hold at some tick in t..t+K. Violated at
//                 tick t+K when Q has not held since t, or at the run's last tick when a duty is
//                 still pending (the mission ended with the duty undone).
// For `respond` only the oldest pending trigger matters (a later trigger has a later deadline
// and is discharged by the same Q), so its state is one small counter: 0 = nothing pending,
// c > 0 = the oldest pending trigger happened c-1 ticks ago. Counter values stay in 0..K+1.
#include <cstdint>
#include <string>
#include <vector>

#include "pdbt/bt/property.hpp"
#include "pdbt/bt/tree.hpp"

namespace pdbt::bt {

/// Pending-trigger counters, one per respond property (Property::counter).
struct MonitorState {
  std::vector<std::uint16_t> counters;
  bool operator==(const MonitorState&) const = default;
};

MonitorState initial_monitor_state(const PropertySet& properties);

/// What one tick did to one property.
enum class TickOutcome : std::uint8_t { None, Violated, Witnessed };

struct MonitorResult {
  /// Per property (PropertySet::properties order).
  std::vector<TickOutcome> outcomes;
  bool any_violation = false;
};

/// Advances every property by one tick: `state` is updated in place. `last` says the run ends
/// with this tick (the root returned SUCCESS/FAILURE and the mission does not repeat), which
/// turns a pending respond duty into a violation. `result` is overwritten (reused to avoid
/// allocation).
void monitor_tick(const PropertySet& properties, const TickView& view, bool last,
                  MonitorState& state, MonitorResult& result);

/// Fills `executing` (per action) from the statuses the nodes returned this tick: an action node
/// performing x that returned RUNNING or SUCCESS executed x.
void executed_actions(const Tree& tree, const Status* node_status, std::size_t action_count,
                      std::vector<bool>& executing);

/// Why `property` failed or was witnessed at this tick, in words: "executing(move) while
/// forbidden(move)", "Boobytrap & executing(move) holds" ...
std::string explain(const Property& property, const TickView& view, const PropertyScope& scope,
                    TickOutcome outcome);

/// A run-time monitor for one concrete run (the simulation, `pdbt run`): records the first
/// violation and the first witness of every property.
class RunMonitor {
 public:
  struct Record {
    int violated_at = 0;   // tick of the first violation, 0 = none
    int witnessed_at = 0;  // reachable: tick of the first witness, 0 = none
    std::string cause;     // explain() at the first violation / witness
  };

  RunMonitor(const PropertySet& properties, PropertyScope scope);
  /// Feeds one tick; returns true when some property was violated at this tick.
  bool tick(const TickView& view, bool last);
  const std::vector<Record>& records() const { return records_; }
  const PropertySet& properties() const { return *properties_; }

 private:
  const PropertySet* properties_;
  PropertyScope scope_;
  MonitorState state_;
  MonitorResult result_;
  std::vector<Record> records_;
};

}  // namespace pdbt::bt
