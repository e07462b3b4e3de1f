// Leaves: the built-in ones, and actions/conditions driven by bindings, the policy gate and
// the oracle.
#include "executor_context.hpp"

namespace pdbt::bt::detail {

Status tick_sleep(Context& c, int n);

namespace {

bool blocked(logic::ActionStatus s) {
  return s == logic::ActionStatus::Forbidden || s == logic::ActionStatus::Conflict;
}

Status bound_leaf(Context& c, int n, Status prev) {
  const Node& nd = c.node(n);
  const LeafBehavior& leaf = nd.leaf;
  const auto action = static_cast<std::size_t>(leaf.performs);
  // The policy gate, on every tick the node is ticked (also while RUNNING).
  if (leaf.performs >= 0 && leaf.gated && c.in.statuses && action < c.in.statuses->size() &&
      blocked((*c.in.statuses)[action])) {
    if (prev == Status::Running) c.halt_node(n);
    c.out.gated.push_back(n);
    return Status::Failure;
  }
  Status s;
  if (leaf.reads >= 0) {
    const auto atom = static_cast<std::size_t>(leaf.reads);
    s = c.in.facts && atom < c.in.facts->size() && (*c.in.facts)[atom] ? Status::Success
                                                                       : Status::Failure;
  } else {
    StatusMask allowed = leaf.outcomes;
    if (allowed == mask_of(Status::Running)) {
      s = Status::Running;
    } else if (allowed == mask_of(Status::Success)) {
      s = Status::Success;
    } else if (allowed == mask_of(Status::Failure)) {
      s = Status::Failure;
    } else if (!c.in.oracle) {
      return c.fail(n, "a non-deterministic leaf was ticked without an oracle");
    } else {
      s = c.in.oracle->leaf_outcome(n, allowed);
      if (!contains(allowed, s))
        return c.fail(n, "the oracle chose an outcome the binding does not allow");
    }
  }
  if (leaf.performs >= 0 && (s == Status::Running || s == Status::Success)) {
    if (action < c.out.executing.size()) c.out.executing[action] = 1;
    c.out.executed.push_back(n);
  }
  if (s == Status::Success) {
    for (const Effect& e : leaf.effects) {
      if (e.target == Effect::Atom) {
        if (static_cast<std::size_t>(e.index) < c.out.next_facts.size())
          c.out.next_facts[static_cast<std::size_t>(e.index)] = e.value != 0;
      } else {
        c.pending->push_back({e.index, e.value});
      }
    }
  }
  return s;
}

}  // namespace

Status tick_leaf(Context& c, int n, Status prev) {
  const Node& nd = c.node(n);
  switch (nd.kind) {
    case NodeKind::AlwaysSuccess:
      return Status::Success;
    case NodeKind::AlwaysFailure:
      return Status::Failure;
    case NodeKind::Script:
      if (nd.params[0] >= 0) c.run(nd.params[0]);
      return Status::Success;
    case NodeKind::ScriptCondition:
      return nd.params[0] >= 0 && c.run(nd.params[0]) != 0 ? Status::Success : Status::Failure;
    case NodeKind::SetBlackboard:
      c.blackboard()[nd.params[0]] = nd.params[1] ? c.blackboard()[nd.params[2]] : nd.params[2];
      return Status::Success;
    case NodeKind::Sleep:
      return tick_sleep(c, n);
    default:
      return bound_leaf(c, n, prev);
  }
}

}  // namespace pdbt::bt::detail
