// The nodes that watch a blackboard entry's update sequence, following BT.CPP 4.10
// (src/decorators/updated_decorator.cpp, src/actions/updated_action.cpp): each remembers the
// Entry::sequence_id it saw last (starting at 0, as a new entry does) and reports whether the
// entry's count differs now. A missing entry is "not updated" and leaves the memory alone.
#include "executor_context.hpp"

namespace pdbt::bt::detail {

bool entry_was_updated(Context& c, int n) {
  std::int32_t* last_seen = c.mem(n);
  const int slot = c.node(n).params[0];
  const ScriptBlackboard entries = c.script_blackboard();
  if (entries.get(slot).type == ScriptType::Absent) return false;
  const std::int32_t previous = *last_seen;
  *last_seen = entries.sequence(slot);
  return previous != *last_seen;
}

// pc 1: the child returned. BT.CPP's still_executing_child_ is the child's stored RUNNING: the
// child keeps it exactly while it runs, and the decorator's halt resets it.
Step tick_entry_updated(Context& c, Frame& f, Status if_not_updated) {
  const int n = f.node;
  const int child = c.child(n, 0);
  if (f.pc == 1) return done(c.child_status);
  if (c.status(child) != Status::Running && !entry_was_updated(c, n)) return done(if_not_updated);
  return c.call(f, child, 1);
}

}  // namespace pdbt::bt::detail
